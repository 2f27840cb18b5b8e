// Native handles after a domain unload (what a script reload in the Unity editor does, and what
// entering play mode with domain reload on does): a child AppDomain spawns a live shelf through
// the stand-in, takes the session's shared preset and preparation, and leaves a preset, a mesh and
// an ageing manager undisposed; it hands back the native ids of every handle it can reach. The
// native library is process-wide, so the parent asks it about those ids before and after
// AppDomain.Unload: each must be live before and stale after (released by RipeSession's
// DomainUnload hook or by the handles' critical finalizers, which Mono runs on unload).
using System;
using System.Collections;
using System.Collections.Generic;
using System.IO;
using System.Reflection;
using System.Runtime.InteropServices;
using NUnit.Framework;
using UnityEngine;

namespace Ripe.Tests.Lifecycle
{
    /// <summary>Runs inside the child domain.</summary>
    public sealed class DomainUnloadProbe : MarshalByRefObject
    {
        // Kept reachable until the domain goes, so only the unload can release them.
        static readonly List<object> s_Forgotten = new List<object>();

        /// <summary>Makes native objects as the package does; returns "HandleType id" per handle found.</summary>
        public string[] MakeObjects()
        {
            Fixture.Player();
            Fixture.Spawner(2, 1, AgeingMode.Live, 16);
            StandIn.Frame();
            StandIn.Frame();
            Preset shared = RipeSession.Builtin("granny_smith");
            RipeSession.Preparation(shared, 16);
            var own = Preset.Builtin("orange");
            s_Forgotten.Add(own);
            s_Forgotten.Add(ProduceMesh.Generate(own, 3, 0.25f, 0));
            s_Forgotten.Add(new AgeingManager(own, 3, 16));
            var roots = new List<object>(s_Forgotten);
            foreach (ProduceItem item in ProduceItem.Active) roots.Add(item);
            foreach (FieldInfo f in typeof(RipeSession).GetFields(BindingFlags.Static | BindingFlags.NonPublic | BindingFlags.Public))
                roots.Add(f.GetValue(null));
            var found = new List<string>();
            foreach (SafeHandle h in HandlesUnder(roots))
                found.Add(h.GetType().Name + " " + unchecked((ulong)h.DangerousGetHandle().ToInt64()));
            return found.ToArray();
        }

        // Every SafeHandle reachable from roots through fields of Ripe types and their collections.
        static IEnumerable<SafeHandle> HandlesUnder(List<object> roots)
        {
            var seen = new HashSet<object>(new ReferenceComparer());
            var todo = new Stack<object>(roots);
            while (todo.Count > 0)
            {
                object o = todo.Pop();
                if (o == null || !seen.Add(o)) continue;
                var handle = o as SafeHandle;
                if (handle != null)
                {
                    if (!handle.IsInvalid && !handle.IsClosed) yield return handle;
                    continue;
                }
                Type t = o.GetType();
                if (o is IDictionary)
                {
                    foreach (DictionaryEntry e in (IDictionary)o) todo.Push(e.Value);
                    continue;
                }
                if (o is IEnumerable && !(o is string))
                {
                    foreach (object e in (IEnumerable)o) todo.Push(e);
                    continue;
                }
                if (t.Namespace == null || !t.Namespace.StartsWith("Ripe", StringComparison.Ordinal)) continue;
                for (Type k = t; k != null && k != typeof(object); k = k.BaseType)
                    foreach (FieldInfo f in k.GetFields(BindingFlags.Instance | BindingFlags.NonPublic | BindingFlags.Public | BindingFlags.DeclaredOnly))
                        if (!f.FieldType.IsPrimitive && f.FieldType != typeof(string)) todo.Push(f.GetValue(o));
            }
        }

        sealed class ReferenceComparer : IEqualityComparer<object>
        {
            public new bool Equals(object a, object b) { return ReferenceEquals(a, b); }
            public int GetHashCode(object o) { return System.Runtime.CompilerServices.RuntimeHelpers.GetHashCode(o); }
        }
    }

    [TestFixture]
    public class DomainUnloadReleasesNativeHandles
    {
        // Liveness by id, straight through the C ABI (each handle struct is one u64, passed by value).
        [DllImport("ripe")] static extern uint ripe_preset_lod_count(ulong preset, out uint count);
        [DllImport("ripe")] static extern uint ripe_mesh_vertex_count(ulong mesh, out UIntPtr count);
        [DllImport("ripe")] static extern uint ripe_ageing_time(ulong ageing, out float days);
        [DllImport("ripe")] static extern uint ripe_ageing_new_from_prep(ulong prep, ulong seed, out ulong ageing);
        [DllImport("ripe")] static extern uint ripe_ageing_free(ulong ageing);
        [DllImport("ripe")] static extern uint ripe_bake_info(ulong bake, [Out] byte[] info);
        [DllImport("ripe")] static extern uint ripe_shelf_stats(ulong shelf, [Out] byte[] stats);

        const uint Ok = 0, InvalidHandle = 2;

        static uint Query(string kind, ulong id)
        {
            switch (kind)
            {
                case "PresetHandle": { uint n; return ripe_preset_lod_count(id, out n); }
                case "MeshHandle": { UIntPtr n; return ripe_mesh_vertex_count(id, out n); }
                case "AgeingHandle": { float d; return ripe_ageing_time(id, out d); }
                case "BakeHandle": return ripe_bake_info(id, new byte[1024]);
                case "ShelfHandle": return ripe_shelf_stats(id, new byte[1024]);
                case "AgeingPrepHandle":
                {
                    ulong a;
                    uint s = ripe_ageing_new_from_prep(id, 1, out a);
                    if (s == Ok) ripe_ageing_free(a);
                    return s;
                }
                default: throw new NotSupportedException("no liveness query for " + kind + ": add one");
            }
        }

        [Test]
        public void EveryHandleAChildDomainHeldIsReleasedWhenItUnloads()
        {
            string dir = Path.GetDirectoryName(typeof(DomainUnloadProbe).Assembly.Location);
            AppDomain child = AppDomain.CreateDomain("ripe-reload", null, new AppDomainSetup { ApplicationBase = dir });
            string[] handles;
            try
            {
                var probe = (DomainUnloadProbe)child.CreateInstanceAndUnwrap(typeof(DomainUnloadProbe).Assembly.FullName, typeof(DomainUnloadProbe).FullName);
                handles = probe.MakeObjects();
            }
            catch
            {
                AppDomain.Unload(child);
                throw;
            }
            var kinds = new HashSet<string>();
            foreach (string h in handles)
            {
                string[] parts = h.Split(' ');
                kinds.Add(parts[0]);
                Assert.AreEqual(Ok, Query(parts[0], ulong.Parse(parts[1])), h + " is live while its domain is");
            }
            // The session's shared objects, the items' live managers and the forgotten objects.
            foreach (string k in new[] { "PresetHandle", "AgeingPrepHandle", "AgeingHandle", "MeshHandle" })
                Assert.IsTrue(kinds.Contains(k), "the child held a " + k + " (found: " + string.Join(", ", handles) + ")");
            Assert.GreaterOrEqual(handles.Length, 6, string.Join(", ", handles));

            AppDomain.Unload(child);

            var leaked = new List<string>();
            foreach (string h in handles)
            {
                string[] parts = h.Split(' ');
                uint s = Query(parts[0], ulong.Parse(parts[1]));
                if (s != InvalidHandle) leaked.Add(h + " (status " + s + ")");
            }
            Assert.IsEmpty(leaked, "native objects still live after the domain unloaded: " + string.Join(", ", leaked.ToArray()));
        }
    }
}
