// Test stand-in for com.unity.render-pipelines.universal ShaderLibrary/ForwardPlusKeyword.deprecated.hlsl
// (URP 17.1+ / Unity 6.1+, where _FORWARD_PLUS was renamed _CLUSTER_LIGHT_LOOP): a shader that
// still uses _FORWARD_PLUS gets a warning and the new keyword.
#ifndef UNIVERSAL_FORWARD_PLUS_KEYWORD_DEPRECATED_INCLUDED
#define UNIVERSAL_FORWARD_PLUS_KEYWORD_DEPRECATED_INCLUDED
#if defined(_FORWARD_PLUS_KEYWORD_DECLARED) || defined(_FORWARD_PLUS)
    #warning _FORWARD_PLUS shader keyword has been deprecated. Please update your shaders to use _CLUSTER_LIGHT_LOOP shader keyword instead.
#endif
#if defined(_FORWARD_PLUS) && !defined(_CLUSTER_LIGHT_LOOP)
    #define _CLUSTER_LIGHT_LOOP 1
#endif
#endif
