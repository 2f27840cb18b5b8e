// The native library's identity: version and ABI version, checked against what this package
// was written for.

using Ripe.Native;

namespace Ripe
{
    /// <summary>Facts about the loaded native library.</summary>
    public static unsafe class RipeLibrary
    {
        /// <summary>The C ABI version this package's bindings were written for.</summary>
        public const uint ExpectedAbiVersion = 1;

        /// <summary>The package version (package.json); equal to the library's version in a release.</summary>
        public const string PackageVersion = "0.1.0";

        private static string _version;

        /// <summary>The native library's version (as in its Cargo.toml).</summary>
        public static string Version
        {
            get
            {
                if (_version == null) _version = NativeCall.Utf8(NativeMethods.ripe_version());
                return _version;
            }
        }

        private static string _outputVersion;
        private static string _presetFormatVersion;

        /// <summary>The output version of the loaded library: 16 hex digits that change whenever
        /// the bytes it makes for the built-in presets change (ripe_output_version). Save it with
        /// every stimulus (the stimulus log does) and compare it before replaying a study: another
        /// value means another Ripe made the saved items and their bytes may differ.</summary>
        public static string OutputVersion
        {
            get
            {
                if (_outputVersion == null) _outputVersion = NativeCall.Utf8(NativeMethods.ripe_output_version());
                return _outputVersion;
            }
        }

        /// <summary>The preset-format version of the loaded library: 16 hex digits of the preset
        /// JSON Schema without its prose (ripe_preset_format_version).</summary>
        public static string PresetFormatVersion
        {
            get
            {
                if (_presetFormatVersion == null) _presetFormatVersion = NativeCall.Utf8(NativeMethods.ripe_preset_format_version());
                return _presetFormatVersion;
            }
        }

        /// <summary>Native objects (presets, meshes, managers, bakes, preparations, shelves) this
        /// process holds through the package's wrappers now: made and not yet disposed or finalized.
        /// A debug counter for leak checks: read it before and after a piece of work that should
        /// leave nothing behind.</summary>
        public static long LiveHandles { get { return NativeHandle.LiveCount; } }

        /// <summary>Native objects adopted by the package's wrappers since the process started
        /// (only grows). A debug counter: a test reads it around a piece of work to count the
        /// native objects it made (e.g. one ageing manager an item, not two).</summary>
        public static long HandlesMade { get { return NativeHandle.AdoptedCount; } }

        /// <summary>The native library's ABI version.</summary>
        public static uint AbiVersion { get { return NativeMethods.ripe_abi_version(); } }

        private static volatile bool _checked;
        private static readonly object Gate = new object();

        /// <summary>Checks the library once per process, at first use (every native object starts
        /// from a Preset, whose factories call this): throws a clear InvalidOperationException
        /// when the library is missing from the build (DllNotFoundException), lacks an entry
        /// point, or has another ABI version. Later calls cost one field read.</summary>
        public static void EnsureReady()
        {
            if (_checked) return;
            lock (Gate)
            {
                if (_checked) return;
                try
                {
                    CheckAbi();
                }
                catch (System.DllNotFoundException e)
                {
                    throw new System.InvalidOperationException("the native ripe library is not in this build: install the package from its release tarball (com.ripe.produce-" + PackageVersion + ".tgz, which holds the libraries) or build it with Tools~/build-native.sh for this platform (" + e.Message + ")", e);
                }
                catch (System.EntryPointNotFoundException e)
                {
                    throw new System.InvalidOperationException("the loaded native ripe library is not the one this package needs (an entry point is missing): rebuild it with Tools~/build-native.sh (" + e.Message + ")", e);
                }
                _checked = true;
            }
        }

        /// <summary>Throws when the loaded library's ABI differs from the bindings'.</summary>
        public static void CheckAbi()
        {
            uint abi = AbiVersion;
            if (abi != ExpectedAbiVersion)
                throw new System.InvalidOperationException("the native ripe library has ABI version " + abi + ", this package needs " + ExpectedAbiVersion + ": rebuild the library (Tools~/build-native.sh)");
        }
    }
}
