// Test stand-in for Unity's built-in CGIncludes/Lighting.cginc with UnityLightingCommon.cginc
// (2021.3.45f1 to 6000.3.22f1): the forward light's colour. The Ripe shaders light with their own
// Lambert term, so nothing else of Lighting.cginc is reached.
#ifndef LIGHTING_INCLUDED
#define LIGHTING_INCLUDED
#include "UnityCG.cginc"
fixed4 _LightColor0;
#endif
