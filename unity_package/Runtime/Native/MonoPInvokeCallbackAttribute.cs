// Marks a static method that native code calls back (reverse P/Invoke). IL2CPP and Mono's full
// AOT find the attribute by its name, in any namespace (Unity's own AOT.MonoPInvokeCallbackAttribute
// lives in UnityEngine, which this .NET layer must not reference), and then generate the
// native-callable wrapper that Marshal.GetFunctionPointerForDelegate returns. Without it an
// IL2CPP player fails at the first callback; the JIT (Mono, the editor) needs nothing.

using System;

namespace Ripe.Native
{
    /// <summary>The delegate type a native callback is called as (see the file header).</summary>
    [AttributeUsage(AttributeTargets.Method)]
    internal sealed class MonoPInvokeCallbackAttribute : Attribute
    {
        /// <summary>Marks a callback called as <paramref name="delegateType"/>.</summary>
        public MonoPInvokeCallbackAttribute(Type delegateType) { DelegateType = delegateType; }

        /// <summary>The delegate type.</summary>
        public Type DelegateType { get; private set; }
    }
}
