// Whether a ShelfSpawner builds a slot from its layout's bake or generates it natively. A bake is
// used only when it is of the slot's stimulus (preset content hash, seed, deformity bits: what
// BakedVariant.Matches compares) and its mesh asset is there; its ageing maps only when the item
// ages in baked mode and the bake holds all three maps (a bake made without ageing maps has none,
// though it still records a time axis). A used bake that another Ripe made (another output
// version) gets a note, logged with the fallbacks. Plain C#: ShelfSpawner gathers the facts, this decides.
using System.Collections.Generic;
using System.Text;

namespace Ripe.Layout
{
    /// <summary>What a slot's item is built from.</summary>
    public enum BakeUse
    {
        /// <summary>Generated natively (no current bake, or its mesh asset is missing).</summary>
        Generate = 0,
        /// <summary>The baked mesh; the ageing runs natively (live or frozen mode, or no baked maps).</summary>
        BakedMesh = 1,
        /// <summary>The baked mesh, base albedo and ageing maps: no native call for the slot.</summary>
        BakedMeshAndMaps = 2,
    }

    /// <summary>What a layout's bake holds for one slot's stimulus (gathered from a BakedVariant).</summary>
    public struct BakeFacts
    {
        /// <summary>The layout has a bake of this slot's stimulus (same preset hash, seed, deformity).</summary>
        public bool Found;
        /// <summary>The bake's mesh asset is present.</summary>
        public bool HasMesh;
        /// <summary>The bake's base albedo is present.</summary>
        public bool HasAlbedo;
        /// <summary>The bake's arrival map is present.</summary>
        public bool HasArrival;
        /// <summary>The bake's departure map is present.</summary>
        public bool HasDeparture;
        /// <summary>The bake's coverage map is present (bakes made before coverage existed lack it).</summary>
        public bool HasCoverage;
        /// <summary>The bake's ramps texture is present.</summary>
        public bool HasRamps;
        /// <summary>Rows of the bake's ramps texture (0: unknown, taken as current). Bakes made
        /// before the regional layers have 8; this package's shaders read
        /// <see cref="BakedTextures.RampRows"/>.</summary>
        public int RampRows;
        /// <summary>The output version of the Ripe that made the bake (RipeLibrary.OutputVersion at
        /// bake time; empty for bakes made before it was recorded).</summary>
        public string OutputVersion;
    }

    /// <summary>The choice for one slot and, when it is not the full bake, why.</summary>
    public struct BakeDecision
    {
        /// <summary>What the item is built from.</summary>
        public BakeUse Use;
        /// <summary>Why the slot does not use its full bake (null when it does, or when the layout has no bake at all).</summary>
        public string Reason;
        /// <summary>Set when a bake is used that another Ripe made (another output version, or
        /// none recorded): the item shows the saved bytes, which a fresh generation by this
        /// library may not reproduce; null otherwise.</summary>
        public string Note;
    }

    /// <summary>Decides per slot between a layout's bake and native generation.</summary>
    public static class BakeUsePolicy
    {
        /// <summary>The choice for a slot whose item ages in baked mode when <paramref name="bakedAgeing"/>.</summary>
        public static BakeDecision Decide(BakeFacts facts, bool bakedAgeing)
        {
            return Decide(facts, bakedAgeing, null);
        }

        /// <summary>As <see cref="Decide(BakeFacts, bool)"/>; when <paramref name="libraryOutputVersion"/>
        /// (RipeLibrary.OutputVersion) is given and a used bake was made by a Ripe with another
        /// output version, the decision carries a <see cref="BakeDecision.Note"/> saying so. The
        /// bake is still used: it is the stimulus the layout saved.</summary>
        public static BakeDecision Decide(BakeFacts facts, bool bakedAgeing, string libraryOutputVersion)
        {
            BakeDecision d = DecideUse(facts, bakedAgeing);
            if (d.Use != BakeUse.Generate && !string.IsNullOrEmpty(libraryOutputVersion) && facts.OutputVersion != libraryOutputVersion)
                d.Note = string.IsNullOrEmpty(facts.OutputVersion)
                    ? "baked by a Ripe that did not record its output version (this library's is " + libraryOutputVersion + "): the saved bytes are shown; bake again to match this library"
                    : "baked by a Ripe with output version " + facts.OutputVersion + " (this library's is " + libraryOutputVersion + "): the saved bytes are shown; bake again to match this library";
            return d;
        }

        static BakeDecision DecideUse(BakeFacts facts, bool bakedAgeing)
        {
            if (!facts.Found)
                return new BakeDecision { Use = BakeUse.Generate, Reason = "no bake of this stimulus (preset hash, seed and deformity): bake the layout again" };
            if (!facts.HasMesh)
                return new BakeDecision { Use = BakeUse.Generate, Reason = "the baked mesh asset is missing" };
            if (!bakedAgeing)
                return new BakeDecision { Use = BakeUse.BakedMesh, Reason = null };
            if (!facts.HasAlbedo)
                return new BakeDecision { Use = BakeUse.BakedMesh, Reason = "the baked base albedo is missing, so the ageing maps are made natively" };
            if (!facts.HasArrival || !facts.HasDeparture || !facts.HasCoverage || !facts.HasRamps)
                return new BakeDecision { Use = BakeUse.BakedMesh, Reason = "the bake has no ageing maps (baked without them), so they are made natively" };
            if (facts.RampRows != 0 && facts.RampRows != BakedTextures.RampRows)
                return new BakeDecision
                {
                    Use = BakeUse.BakedMesh,
                    Reason = "the bake's ramps texture has " + facts.RampRows + " rows, this package's shaders read " + BakedTextures.RampRows
                        + " (a bake made before the part regions' layers), so the ageing maps are made natively: bake the layout again",
                };
            return new BakeDecision { Use = BakeUse.BakedMeshAndMaps, Reason = null };
        }
    }

    /// <summary>Collects the slots that fall back, for one log line per spawn.</summary>
    public sealed class BakeUseReport
    {
        readonly SortedDictionary<string, List<int>> byReason = new SortedDictionary<string, List<int>>(System.StringComparer.Ordinal);
        int baked, meshOnly, generated;

        /// <summary>Records slot <paramref name="slot"/>'s decision.</summary>
        public void Add(int slot, BakeDecision decision)
        {
            if (decision.Use == BakeUse.BakedMeshAndMaps) baked++;
            else if (decision.Use == BakeUse.BakedMesh) meshOnly++;
            else generated++;
            if (decision.Reason != null) Note(slot, decision.Reason);
            if (decision.Note != null) Note(slot, decision.Note);
        }

        void Note(int slot, string reason)
        {
            List<int> slots;
            if (!byReason.TryGetValue(reason, out slots))
            {
                slots = new List<int>();
                byReason.Add(reason, slots);
            }
            slots.Add(slot);
        }

        /// <summary>Slots built entirely from the bake.</summary>
        public int Baked { get { return baked; } }
        /// <summary>Slots with a baked mesh and native ageing.</summary>
        public int MeshOnly { get { return meshOnly; } }
        /// <summary>Slots generated natively.</summary>
        public int Generated { get { return generated; } }

        /// <summary>True when some slot fell back, or used a bake another Ripe made: worth one log line.</summary>
        public bool HasFallbacks { get { return byReason.Count > 0; } }

        /// <summary>One message naming each reason with its slots (sorted), or null when none fell back.</summary>
        public string Message(string layoutName)
        {
            if (byReason.Count == 0) return null;
            var sb = new StringBuilder();
            sb.Append("Ripe: layout '").Append(layoutName).Append("': ")
              .Append(baked).Append(" slot(s) from the bake, ")
              .Append(meshOnly).Append(" with a baked mesh and native ageing, ")
              .Append(generated).Append(" generated");
            foreach (var pair in byReason)
            {
                pair.Value.Sort();
                sb.Append("; slot");
                if (pair.Value.Count > 1) sb.Append('s');
                sb.Append(' ').Append(string.Join(", ", pair.Value.ConvertAll(s => s.ToString(System.Globalization.CultureInfo.InvariantCulture)).ToArray()))
                  .Append(": ").Append(pair.Key);
            }
            return sb.ToString();
        }
    }
}
