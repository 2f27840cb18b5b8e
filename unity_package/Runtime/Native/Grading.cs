// Calibrated deformity levels and grading classes (ripe_level_find, ripe_grade): the item of
// level k of N for a seed, so a study shows levels participants can tell apart, and an item's
// marketing class at given days, so it can show "bananas at the first day of Class II".

using System;
using System.Text;
using Ripe.Native;

namespace Ripe
{
    /// <summary>A marketing class, best first (the standards' "Extra" Class, Class I, Class II).</summary>
    public enum GradeClass
    {
        /// <summary>"Extra" Class.</summary>
        Extra = 0,
        /// <summary>Class I.</summary>
        I = 1,
        /// <summary>Class II.</summary>
        II = 2,
        /// <summary>Meets none of the classes.</summary>
        OutOfGrade = 3,
    }

    /// <summary>The item of a calibrated level: what replays it without the level machinery
    /// (generate with <see cref="ItemSeed"/> and <see cref="Deformity"/>).</summary>
    public struct LevelItem
    {
        /// <summary>The seed asked for.</summary>
        public ulong Seed;
        /// <summary>The seed the item is generated with.</summary>
        public ulong ItemSeed;
        /// <summary>Which redraw of the seed gave the item (0: the seed itself).</summary>
        public int Redraw;
        /// <summary>The level asked for, 1..Levels (1 the most standard).</summary>
        public int Level;
        /// <summary>How many levels.</summary>
        public int Levels;
        /// <summary>The effective deformity in [0, 1].</summary>
        public float Deformity;
        /// <summary>The item's shape deviation.</summary>
        public float Deviation;
        /// <summary>The level's band of deviation, lowest value.</summary>
        public float BandLow;
        /// <summary>The level's band, highest value (infinity for the top level).</summary>
        public float BandHigh;
    }

    /// <summary>An item's grade at one day.</summary>
    public struct DayGrade
    {
        /// <summary>The day graded.</summary>
        public float Day;
        /// <summary>Size in mm under the standard's measure (diameter or length).</summary>
        public float SizeMm;
        /// <summary>The class: the worst of skin, size and shape (the stalk taken as intact).</summary>
        public GradeClass Class;
        /// <summary>The class from skin defects alone.</summary>
        public GradeClass SkinClass;
        /// <summary>The class from size alone.</summary>
        public GradeClass SizeClass;
        /// <summary>The class from shape deviation (Ripe's own mapping).</summary>
        public GradeClass ShapeClass;
        /// <summary>Separate defects on the skin.</summary>
        public int DefectCount;
        /// <summary>Largest single defect, cm² on the surface.</summary>
        public float LargestDefectCm2;
        /// <summary>All defects together, cm².</summary>
        public float TotalDefectCm2;
        /// <summary>Longest elongated defect, cm (0 when none).</summary>
        public float LongestElongatedCm;
    }

    /// <summary>Levels and grades of a species' items.</summary>
    public static unsafe class Grading
    {
        /// <summary>Finds the item of level <paramref name="level"/> of <paramref name="levels"/>
        /// for <paramref name="seed"/>: deterministic, its deviation in that level's band of the
        /// species' committed table, neighbouring bands disjoint. Costs a few generations.</summary>
        /// <exception cref="RipeException">InvalidArgument (levels outside 1..10, level outside 1..levels, no item within the redraw limit).</exception>
        public static LevelItem FindLevel(Preset preset, ulong seed, int level, int levels)
        {
            if (preset == null) throw new ArgumentNullException("preset");
            if (level < 1) throw new ArgumentOutOfRangeException("level", level, "a level is 1 or more");
            if (levels < 1) throw new ArgumentOutOfRangeException("levels", levels, "a level count is 1 or more");
            RipeLevelItem item;
            using (var use = preset.Handle.Use("Preset"))
                NativeCall.Check(NativeMethods.ripe_level_find(new RipePreset { id = use.Id }, seed, (uint)level, (uint)levels, &item));
            return new LevelItem
            {
                Seed = item.seed,
                ItemSeed = item.item_seed,
                Redraw = (int)item.redraw,
                Level = (int)item.level,
                Levels = (int)item.levels,
                Deformity = item.deformity,
                Deviation = item.deviation,
                BandLow = item.band_lo,
                BandHigh = item.band_hi,
            };
        }

        /// <summary>Grades item (<paramref name="seed"/>, <paramref name="deformity"/>) at each of
        /// <paramref name="days"/>: defects in cm² on the surface from a
        /// <paramref name="textureSize"/>² bake, size, and class under <paramref name="standard"/>
        /// (null: the species' own standard). Costs one generation and one bake.</summary>
        /// <exception cref="RipeException">InvalidArgument (a day outside the ageing, naming days[i]; deformity; size), UnknownName (standard).</exception>
        public static DayGrade[] Grade(Preset preset, ulong seed, float deformity, int textureSize, float[] days, string standard = null)
        {
            if (preset == null) throw new ArgumentNullException("preset");
            if (days == null) throw new ArgumentNullException("days");
            if (textureSize <= 0) throw new ArgumentOutOfRangeException("textureSize", textureSize, "a texture size is positive");
            var rows = new RipeGrade[days.Length];
            byte[] name = standard == null ? null : Encoding.UTF8.GetBytes(standard);
            fixed (float* d = days.Length == 0 ? new float[1] : days)
            fixed (RipeGrade* o = rows.Length == 0 ? new RipeGrade[1] : rows)
            fixed (byte* s = name == null || name.Length == 0 ? new byte[1] : name)
            {
                using (var use = preset.Handle.Use("Preset"))
                    NativeCall.Check(NativeMethods.ripe_grade(new RipePreset { id = use.Id }, seed, deformity, (uint)textureSize,
                        name == null ? null : s, (UIntPtr)(uint)(name == null ? 0 : name.Length),
                        d, (UIntPtr)(uint)days.Length, o, (UIntPtr)(uint)days.Length));
            }
            var result = new DayGrade[rows.Length];
            for (int i = 0; i < rows.Length; i++)
            {
                RipeGrade g = rows[i];
                result[i] = new DayGrade
                {
                    Day = g.day,
                    SizeMm = g.size_mm,
                    Class = (GradeClass)g.class_,
                    SkinClass = (GradeClass)g.skin_class,
                    SizeClass = (GradeClass)g.size_class,
                    ShapeClass = (GradeClass)g.shape_class,
                    DefectCount = (int)g.defect_count,
                    LargestDefectCm2 = g.largest_defect_cm2,
                    TotalDefectCm2 = g.total_defect_cm2,
                    LongestElongatedCm = g.longest_elongated_cm,
                };
            }
            return result;
        }

        /// <summary>The first of <paramref name="grades"/> (in their order) at class
        /// <paramref name="c"/> or worse, or null when none is.</summary>
        public static float? FirstDayAtOrWorse(DayGrade[] grades, GradeClass c)
        {
            if (grades == null) throw new ArgumentNullException("grades");
            foreach (DayGrade g in grades)
                if (g.Class >= c) return g.Day;
            return null;
        }
    }
}
