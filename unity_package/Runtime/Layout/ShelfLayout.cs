// The curated shelf: per slot, which stimulus (preset by asset and content hash, seed, deformity)
// and from which day it ages, plus the assets a bake made for it. A ShelfSpawner uses a layout
// instead of its random policy. All editing goes through ShelfLayoutModel (plain C#, tested).
using System;
using System.Collections.Generic;
using Ripe.Layout;
using UnityEngine;

namespace Ripe
{
    /// <summary>Assets baked for one stimulus, so a build needs no generation at start-up.</summary>
    [Serializable]
    public class BakedVariant
    {
        /// <summary>The stimulus's preset content hash.</summary>
        public string PresetHash = "";
        /// <summary>The stimulus's seed.</summary>
        public ulong Seed;
        /// <summary>The stimulus's deformity.</summary>
        public float Deformity;
        /// <summary>The mesh (Unity's left-handed space).</summary>
        public Mesh Mesh;
        /// <summary>The base albedo, before any ageing: raw sRGB bytes sampled without conversion, as the baked shader expects (a layout's bake imports it from PNG, block-compressed per platform: <see cref="BakedTextures"/>).</summary>
        public Texture2D Albedo;
        /// <summary>Per-texel arrival days of up to 4 ageing layers (RGBA half floats); null when ageing is not baked.</summary>
        public Texture2D Arrival;
        /// <summary>Per-texel departure days of the same layers (RGBA half floats); null when ageing is not baked.</summary>
        public Texture2D Departure;
        /// <summary>Each layer's coverage of the texel (RGBA32, channel k = layer k, 0–255: anti-aliased outlines); null when ageing is not baked.</summary>
        public Texture2D Coverage;
        /// <summary>The layers' colour ramps (RGBA float); null when ageing is not baked.</summary>
        public Texture2D Ramps;
        /// <summary>The skin's relief before any ageing (R16, 32768 = undisplaced), where the baked composite's height starts; null when ageing is not baked (and in bakes made before it existed: the item then shows no base relief).</summary>
        public Texture2D Relief;
        /// <summary>The baked time axis for the shader's <c>_RipeTime</c>: start day, 1 when a departure map is bound (always with the baked maps, as AgeingSurface), end day, layer count.</summary>
        public Vector4 Time;
        /// <summary>Each layer's ramp length in days, for <c>_RipeRampDays</c>.</summary>
        public Vector4 RampDays;
        /// <summary>Height scale in millimetres, for <c>_RipeHeightScaleMm</c>.</summary>
        public float HeightScaleMm;
        /// <summary>The output version of the Ripe that made this bake (RipeLibrary.OutputVersion;
        /// empty for bakes made before it was recorded): a spawn notes bakes made by another.</summary>
        public string OutputVersion = "";
        /// <summary>For the bake of a slot that asked for a calibrated level: how many levels
        /// (0: a plain stimulus, the fields below unused).</summary>
        public int Levels;
        /// <summary>The level asked for, 1..<see cref="Levels"/>.</summary>
        public int Level;
        /// <summary>The seed the level was asked for (<see cref="Seed"/> is the item's).</summary>
        public ulong RequestedSeed;
        /// <summary>Which redraw of the requested seed gave the item.</summary>
        public int Redraw;
        /// <summary>The item's shape deviation, inside its level's band.</summary>
        public float Deviation;

        /// <summary>The level search's answer this bake recorded, or null for a plain stimulus.</summary>
        public LevelPick? LevelPick
        {
            get
            {
                if (Levels <= 0) return null;
                return new LevelPick
                {
                    RequestedSeed = RequestedSeed, ItemSeed = Seed, Redraw = Redraw, Level = Level,
                    Levels = Levels, Deformity = Deformity, Deviation = Deviation,
                };
            }
        }

        /// <summary>Records <paramref name="pick"/> (the search that chose this bake's stimulus).</summary>
        public void RecordLevel(LevelPick pick)
        {
            Levels = pick.Levels;
            Level = pick.Level;
            RequestedSeed = pick.RequestedSeed;
            Redraw = pick.Redraw;
            Deviation = pick.Deviation;
        }
        /// <summary>How the item lies at rest on a flat shelf (ProduceItem.RestRotationOf its mesh,
        /// Unity space), so a spawn from the bake lays it down with no native call; all zeros in
        /// bakes made before it was recorded (the spawner then stands the item upright).</summary>
        public Quaternion RestRotation;
        /// <summary>The mesh's bounds turned by <see cref="RestRotation"/> (ProduceItem.RestedBounds),
        /// so a spawn from the bake places the item without reading its vertices; zero size in bakes
        /// made before it was recorded (the spawner then computes it).</summary>
        public Bounds RestedBounds;
        /// <summary>The item lies along its length and <see cref="RestRotation"/> lays that length
        /// along +x (ProduceItem.LiesAlongBoard): the spawner keeps it along the board. False in
        /// bakes made before it was recorded (their items get the slot's random yaw).</summary>
        public bool LiesAlongBoard;

        /// <summary>What <paramref name="bake"/> holds, for <see cref="BakeUsePolicy"/>: its assets'
        /// presence (Unity's null test, so a deleted asset counts as missing); nothing when null.</summary>
        public static BakeFacts FactsOf(BakedVariant bake)
        {
            if (bake == null) return new BakeFacts();
            return new BakeFacts
            {
                Found = true,
                HasMesh = bake.Mesh != null,
                HasAlbedo = bake.Albedo != null,
                HasArrival = bake.Arrival != null,
                HasDeparture = bake.Departure != null,
                HasCoverage = bake.Coverage != null,
                HasRamps = bake.Ramps != null,
                RampRows = bake.Ramps != null ? bake.Ramps.height : 0,
                OutputVersion = bake.OutputVersion ?? "",
            };
        }

        /// <summary>True when this bake is of the stimulus that <paramref name="slot"/> holds.</summary>
        public bool Matches(SlotAssignment slot)
        {
            return slot != null && slot.PresetHash == PresetHash && slot.Seed == Seed
                && FloatBits.Of(slot.Deformity) == FloatBits.Of(Deformity);
        }
    }

    /// <summary>A curated shelf layout.</summary>
    [CreateAssetMenu(fileName = "ShelfLayout", menuName = "Ripe/Shelf Layout", order = 300)]
    public class ShelfLayout : ScriptableObject
    {
        [SerializeField] LayoutData layout = new LayoutData();
        [SerializeField] List<PresetAsset> presets = new List<PresetAsset>();
        [SerializeField] List<BakedVariant> baked = new List<BakedVariant>();
        [SerializeField] string bakedLayoutHash = "";

        [NonSerialized] ShelfLayoutModel model;

        /// <summary>The filled slots, sorted by slot index (read by <c>ShelfSpawner</c>).</summary>
        public IReadOnlyList<SlotAssignment> Slots { get { return Model.Slots; } }

        /// <summary>Number of slots on the shelf.</summary>
        public int SlotCount { get { return Model.SlotCount; } }

        /// <summary>The editing model over this asset's data (record an Undo before editing).</summary>
        public ShelfLayoutModel Model
        {
            get
            {
                if (layout == null) layout = new LayoutData();
                if (model == null || !model.Wraps(layout)) model = new ShelfLayoutModel(layout);
                return model;
            }
        }

        /// <summary>The SHA-256 layout hash (see <see cref="LayoutHash"/>) a study reports.</summary>
        public string ComputeHash()
        {
            return Model.Hash();
        }

        /// <summary>The preset assets the slots refer to.</summary>
        public IReadOnlyList<PresetAsset> Presets { get { return presets; } }

        /// <summary>The preset asset with content hash <paramref name="contentHash"/>, or null.</summary>
        public PresetAsset FindPreset(string contentHash)
        {
            foreach (var p in presets)
                if (p != null && p.ContentHash == contentHash) return p;
            return null;
        }

        /// <summary>Adds <paramref name="preset"/> to the referenced presets (once).</summary>
        public void RegisterPreset(PresetAsset preset)
        {
            if (preset == null) throw new ArgumentNullException("preset");
            if (!presets.Contains(preset)) presets.Add(preset);
        }

        /// <summary>Slots whose preset asset is missing or whose preset changed since curation.</summary>
        public List<LayoutProblem> CheckPresets()
        {
            var problems = new List<LayoutProblem>();
            var slots = Model.Slots;
            for (int i = 0; i < slots.Count; i++)
            {
                if (FindPreset(slots[i].PresetHash) == null)
                    problems.Add(new LayoutProblem("Slots[" + i + "]", "no preset asset with hash " + slots[i].PresetHash
                        + " (preset \"" + slots[i].PresetId + "\" missing, or edited since it was curated)"));
            }
            return problems;
        }

        /// <summary>The bake of the stimulus in <paramref name="slot"/>, or null when not baked.</summary>
        public BakedVariant FindBaked(SlotAssignment slot)
        {
            foreach (var b in baked)
                if (b != null && b.Matches(slot)) return b;
            return null;
        }

        /// <summary>
        /// The bake a level search of this layout recorded for level <paramref name="level"/> of
        /// <paramref name="levels"/> for <paramref name="seed"/> of the preset with content hash
        /// <paramref name="presetHash"/>, made by a Ripe of output version
        /// <paramref name="outputVersion"/> (another version's search may choose another item), or
        /// null: then the search runs.
        /// </summary>
        public BakedVariant FindBakedLevel(string presetHash, ulong seed, int level, int levels, string outputVersion)
        {
            if (levels <= 0 || string.IsNullOrEmpty(outputVersion)) return null;
            foreach (var b in baked)
                if (b != null && b.Levels == levels && b.Level == level && b.RequestedSeed == seed
                    && b.PresetHash == presetHash && b.OutputVersion == outputVersion)
                    return b;
            return null;
        }

        /// <summary>The baked variants.</summary>
        public IReadOnlyList<BakedVariant> Baked { get { return baked; } }

        /// <summary>The layout hash when the bake was made; equal to <see cref="ComputeHash"/> while it is current.</summary>
        public string BakedLayoutHash { get { return bakedLayoutHash; } }

        /// <summary>Replaces the baked variants (called by the editor's baker).</summary>
        public void SetBaked(IEnumerable<BakedVariant> variants, string layoutHash)
        {
            baked = new List<BakedVariant>(variants);
            bakedLayoutHash = layoutHash ?? "";
        }
    }
}
