<!-- IL2CPP managed code stripping: keep what only reflection or native code reaches.
     - Ripe.Runtime: the MonoBehaviours' messages (Awake, OnEnable, Update...) and the
       [RuntimeInitializeOnLoadMethod] reset are called by the engine, and serialized fields are
       written by it; the P/Invoke declarations (Ripe.Native.NativeMethods) are what the native
       plug-in is bound through. Keeping the assembly whole costs little (it is small). -->
<linker>
  <assembly fullname="Ripe.Runtime" preserve="all" />
</linker>
