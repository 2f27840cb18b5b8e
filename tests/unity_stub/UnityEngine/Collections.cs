// Stand-in of Unity.Collections' NativeArray and its unsafe utility (in UnityEngine.CoreModule):
// a view of unmanaged memory that a mesh or texture of the stand-in owns (Unity's GetVertexData,
// GetIndexData and GetPixelData also return views of memory the engine owns).
using System;
using System.Runtime.InteropServices;

namespace Unity.Collections
{
    // ref: Runtime/Export/NativeArray/NativeArray.cs (public unsafe struct NativeArray<T> : IDisposable, IEnumerable<T>, IEquatable<NativeArray<T>> where T : struct)
    public unsafe partial struct NativeArray<T> where T : struct
    {
        internal IntPtr m_Buffer;
        internal int m_Length;
        internal bool m_ReadOnly;

        internal NativeArray(IntPtr buffer, int length, bool readOnly)
        {
            m_Buffer = buffer;
            m_Length = length;
            m_ReadOnly = readOnly;
        }

        // ref: Runtime/Export/NativeArray/NativeArray.cs (public int Length)
        public int Length { get { return m_Length; } }

        // ref: Runtime/Export/NativeArray/NativeArray.cs (public T this[int index])
        public T this[int index]
        {
            get
            {
                Check(index);
                return (T)Marshal.PtrToStructure(m_Buffer + index * Marshal.SizeOf(typeof(T)), typeof(T));
            }
            set
            {
                Check(index);
                if (m_ReadOnly) throw new InvalidOperationException("The NativeArray can not be written to because it is read-only");
                Marshal.StructureToPtr(value, m_Buffer + index * Marshal.SizeOf(typeof(T)), false);
            }
        }

        void Check(int index)
        {
            if (m_Buffer == IntPtr.Zero) throw new ObjectDisposedException("NativeArray");
            if ((uint)index >= (uint)m_Length) throw new IndexOutOfRangeException("Index " + index + " is out of range of '" + m_Length + "' Length.");
        }
    }
}

namespace Unity.Collections.LowLevel.Unsafe
{
    // ref: Runtime/Export/NativeArray/NativeArray.cs (public static class NativeArrayUnsafeUtility)
    public static partial class NativeArrayUnsafeUtility
    {
        // ref: Runtime/Export/NativeArray/NativeArray.cs (public static unsafe void* GetUnsafePtr<T>(this NativeArray<T> nativeArray) where T : struct)
        public static unsafe void* GetUnsafePtr<T>(this NativeArray<T> nativeArray) where T : struct
        {
            if (nativeArray.m_ReadOnly) throw new InvalidOperationException("the NativeArray is read-only: use GetUnsafeReadOnlyPtr");
            return (void*)nativeArray.m_Buffer;
        }
        // ref: Runtime/Export/NativeArray/NativeArray.cs (public static unsafe void* GetUnsafeReadOnlyPtr<T>(this NativeArray<T> nativeArray) where T : struct)
        public static unsafe void* GetUnsafeReadOnlyPtr<T>(this NativeArray<T> nativeArray) where T : struct { return (void*)nativeArray.m_Buffer; }
    }
}
