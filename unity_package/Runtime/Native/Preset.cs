// A species preset loaded in the native library: a built-in one or one from JSON text.

using System;
using System.Text;
using Ripe.Native;

namespace Ripe
{
    /// <summary>The outcome of validating preset JSON: one line per problem, each with its JSON path.</summary>
    public sealed class PresetValidation
    {
        internal PresetValidation(RipeError verdict, string report)
        {
            Verdict = verdict;
            Report = report;
            Problems = report.Length == 0 ? new string[0] : report.Split('\n');
        }

        /// <summary>Whether the preset is valid.</summary>
        public bool IsValid { get { return Verdict == RipeError.Ok; } }

        /// <summary>Ok, or the error loading it would raise (Json, InvalidPreset, Limit).</summary>
        public RipeError Verdict { get; private set; }

        /// <summary>The whole report (empty for a valid preset).</summary>
        public string Report { get; private set; }

        /// <summary>Each problem, <c>json.path: message</c>.</summary>
        public string[] Problems { get; private set; }
    }

    /// <summary>A loaded, validated species preset. Immutable: usable from any thread.</summary>
    public sealed unsafe class Preset : IDisposable
    {
        internal readonly PresetHandle Handle = new PresetHandle();
        private string _id, _hash;

        private Preset() { }

        /// <summary>The ids of the built-in presets, in the library's fixed order.</summary>
        public static string[] BuiltinIds()
        {
            RipeLibrary.EnsureReady();
            int n = checked((int)NativeMethods.ripe_preset_builtin_count().ToUInt64());
            var ids = new string[n];
            for (int i = 0; i < n; i++)
            {
                UIntPtr index = (UIntPtr)(uint)i;
                ids[i] = NativeCall.CopyString((b, l, o) => NativeMethods.ripe_preset_builtin_name(index, b, l, o));
            }
            return ids;
        }

        /// <summary>Loads a built-in preset by id.</summary>
        /// <exception cref="RipeException">UnknownName, with the list of built-in ids.</exception>
        public static Preset Builtin(string id)
        {
            if (id == null) throw new ArgumentNullException("id");
            RipeLibrary.EnsureReady();
            byte[] name = Encoding.UTF8.GetBytes(id);
            var preset = new Preset();
            RipePreset handle;
            fixed (byte* p = name.Length == 0 ? new byte[1] : name)
                NativeCall.Check(NativeMethods.ripe_preset_load_builtin(p, (UIntPtr)(uint)name.Length, &handle));
            preset.Handle.Adopt(handle.id);
            return preset;
        }

        /// <summary>Parses and validates preset JSON.</summary>
        /// <exception cref="RipeException">Json or InvalidPreset, the message naming every problem by its JSON path.</exception>
        public static Preset FromJson(string json)
        {
            if (json == null) throw new ArgumentNullException("json");
            RipeLibrary.EnsureReady();
            byte[] text = Encoding.UTF8.GetBytes(json);
            var preset = new Preset();
            RipePreset handle;
            fixed (byte* p = text.Length == 0 ? new byte[1] : text)
                NativeCall.Check(NativeMethods.ripe_preset_load_json(p, (UIntPtr)(uint)text.Length, &handle));
            preset.Handle.Adopt(handle.id);
            return preset;
        }

        /// <summary>Validates preset JSON without loading it.</summary>
        public static PresetValidation Validate(string json)
        {
            RipeLibrary.EnsureReady();
            if (json == null) throw new ArgumentNullException("json");
            byte[] text = Encoding.UTF8.GetBytes(json);
            fixed (byte* p = text.Length == 0 ? new byte[1] : text)
            {
                byte* tp = p;
                UIntPtr len = (UIntPtr)(uint)text.Length;
                RipeStatus verdict = RipeStatus.Ok;
                string report = NativeCall.CopyString((b, l, o) =>
                {
                    RipeStatus v;
                    RipeStatus s = NativeMethods.ripe_preset_validate_json(tp, len, b, l, o, &v);
                    if (s == RipeStatus.Ok) verdict = v;
                    return s;
                });
                return new PresetValidation((RipeError)(int)verdict, report);
            }
        }

        /// <summary>The preset's id (<c>granny_smith</c>).</summary>
        public string Id
        {
            get
            {
                if (_id == null)
                {
                    using (var use = Handle.Use("Preset"))
                    {
                        var h = new RipePreset { id = use.Id };
                        _id = NativeCall.CopyString((b, l, o) => NativeMethods.ripe_preset_id(h, b, l, o));
                    }
                }
                else if (Handle.IsClosed) throw new ObjectDisposedException("Preset");
                return _id;
            }
        }

        /// <summary>The preset's content hash: 64 lowercase hex digits of SHA-256 over its
        /// canonical JSON. A study reports it with seed and deformity.</summary>
        public string Hash
        {
            get
            {
                if (_hash == null)
                {
                    using (var use = Handle.Use("Preset"))
                    {
                        var h = new RipePreset { id = use.Id };
                        _hash = NativeCall.CopyString((b, l, o) => NativeMethods.ripe_preset_content_hash(h, b, l, o));
                    }
                }
                else if (Handle.IsClosed) throw new ObjectDisposedException("Preset");
                return _hash;
            }
        }

        /// <summary>The number of LODs every variant of this preset has.</summary>
        public int LodCount
        {
            get
            {
                uint n;
                using (var use = Handle.Use("Preset"))
                    NativeCall.Check(NativeMethods.ripe_preset_lod_count(new RipePreset { id = use.Id }, &n));
                return (int)n;
            }
        }

        /// <summary>Releases the native preset (meshes and managers made from it stay valid).</summary>
        public void Dispose()
        {
            Handle.Dispose();
        }

        /// <inheritdoc />
        public override string ToString()
        {
            return Handle.IsClosed ? "Preset (disposed)" : "Preset " + Id;
        }
    }
}
