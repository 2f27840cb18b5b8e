// SafeHandles over the C ABI's id handles (a u64: type tag, generation, slot), after
// wasmtime-dotnet: each wrapper owns one, ReleaseHandle calls the native _free, and every native
// call holds a reference (DangerousAddRef) so a concurrent Dispose cannot free the object mid-call.
// The ids are stored in the handle's IntPtr, so the package supports 64-bit processes only (every
// platform it targets is 64-bit); a 32-bit process gets PlatformNotSupportedException.

using System;
using System.Runtime.InteropServices;

namespace Ripe
{
    /// <summary>A native id handle; zero is the null handle.</summary>
    internal abstract class NativeHandle : SafeHandle
    {
        protected NativeHandle() : base(IntPtr.Zero, true)
        {
            if (IntPtr.Size != 8)
                throw new PlatformNotSupportedException("Ripe needs a 64-bit process (its native handles are 64-bit ids)");
        }

        static long s_live;
        static long s_adopted;

        /// <summary>Native objects adopted by wrappers since the process started (never goes
        /// down): a debug counter for tests that check work is not done twice.</summary>
        internal static long AdoptedCount { get { return System.Threading.Interlocked.Read(ref s_adopted); } }

        /// <summary>Native objects held through wrappers at this moment, every type together: adopted
        /// and not yet released (by Dispose, or the critical finalizer). A debug counter: a test
        /// reads it before and after something that must not leak.</summary>
        internal static long LiveCount { get { return System.Threading.Interlocked.Read(ref s_live); } }

        /// <summary>Takes ownership of a native id (once; the null id is not counted).</summary>
        public void Adopt(ulong id)
        {
            if (!IsInvalid) throw new InvalidOperationException("the handle already owns native id " + Id);
            SetHandle(new IntPtr(unchecked((long)id)));
            if (id != 0)
            {
                System.Threading.Interlocked.Increment(ref s_live);
                System.Threading.Interlocked.Increment(ref s_adopted);
            }
        }

        /// <summary>The native id.</summary>
        public ulong Id { get { return unchecked((ulong)handle.ToInt64()); } }

        public override bool IsInvalid { get { return handle == IntPtr.Zero; } }

        protected override bool ReleaseHandle()
        {
            Free(Id);
            System.Threading.Interlocked.Decrement(ref s_live);
            return true;
        }

        /// <summary>Calls the native _free of this handle type (which ignores stale ids).</summary>
        protected abstract void Free(ulong id);

        /// <summary>A reference held for the length of one native call; throws
        /// ObjectDisposedException (named after <paramref name="owner"/>) once the handle is closed.</summary>
        public Lease Use(string owner)
        {
            if (IsClosed) throw new ObjectDisposedException(owner);
            bool added = false;
            DangerousAddRef(ref added);
            return new Lease(this, added, Id);
        }

        /// <summary>A held reference; Dispose releases it. A struct, so `using` does not allocate.</summary>
        public struct Lease : IDisposable
        {
            private readonly NativeHandle _handle;
            private readonly bool _added;

            /// <summary>The native id for the call.</summary>
            public readonly ulong Id;

            internal Lease(NativeHandle handle, bool added, ulong id)
            {
                _handle = handle;
                _added = added;
                Id = id;
            }

            public void Dispose()
            {
                if (_added) _handle.DangerousRelease();
            }
        }
    }

    internal sealed class PresetHandle : NativeHandle
    {
        protected override void Free(ulong id) { Ripe.Native.NativeMethods.ripe_preset_free(new Ripe.Native.RipePreset { id = id }); }
    }

    internal sealed class MeshHandle : NativeHandle
    {
        protected override void Free(ulong id) { Ripe.Native.NativeMethods.ripe_mesh_free(new Ripe.Native.RipeMesh { id = id }); }
    }
}
