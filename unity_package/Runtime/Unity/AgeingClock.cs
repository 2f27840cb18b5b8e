// The scene's ageing clock: one per scene, maps real seconds to simulated days (AgeingTimeline)
// and drives the live-ageing scheduler and the baked shaders' global day.

using UnityEngine;

namespace Ripe
{
    /// <summary>One per scene: simulated days for every ageing item (speed, pause, jump to a day).
    /// It runs on unscaled time, so an experimenter's Time.timeScale does not change ageing.</summary>
    [DisallowMultipleComponent]
    [DefaultExecutionOrder(-100)]
    [AddComponentMenu("Ripe/Ageing Clock")]
    public sealed partial class AgeingClock : MonoBehaviour
    {
        [Tooltip("Simulated day of the scene when it starts.")]
        [SerializeField] float startDay = 0f;

        [Tooltip("Simulated days per real second.")]
        [SerializeField] float daysPerSecond = (float)AgeingTimeline.DefaultDaysPerSecond;

        [Tooltip("Start paused.")]
        [SerializeField] bool startPaused = false;

        [Tooltip("Main-thread time live ageing may spend per frame, in milliseconds, across all items.")]
        [SerializeField] float frameBudgetMilliseconds = (float)LiveAgeingScheduler.DefaultBudgetMilliseconds;

        [Tooltip("Hybrid items: bytes of session tiles uploaded per frame at most, over all items.")]
        [SerializeField] int uploadBudgetBytes = AgeingShelf.DefaultBudgetBytes;

        AgeingTimeline _timeline;
        LiveAgeingScheduler _scheduler;
        LiveShelfDriver _shelves;

        /// <summary>The global shader property holding the scene's day (baked ageing reads it).</summary>
        public static readonly int SceneDayProperty = Shader.PropertyToID("_RipeSceneDay");

        /// <summary>The clock of the scene (the last one enabled), or null.</summary>
        public static AgeingClock Active { get; private set; }

        /// <summary>The pure timeline behind the component.</summary>
        public AgeingTimeline Timeline { get { Init(); return _timeline; } }

        /// <summary>The live-ageing scheduler that surfaces register with.</summary>
        public LiveAgeingScheduler Scheduler { get { Init(); return _scheduler; } }

        /// <summary>The native shelves of the hybrid items (AgeingMode.Hybrid) that register with it.</summary>
        public LiveShelfDriver Shelves { get { Init(); return _shelves; } }

        /// <summary>The scene's simulated day.</summary>
        public double Day { get { return Timeline.Day; } }

        /// <summary>Simulated days per real second.</summary>
        public double Speed { get { return Timeline.Speed; } set { Timeline.Speed = value; } }

        /// <summary>Whether the clock stands still.</summary>
        public bool Paused { get { return Timeline.Paused; } set { Timeline.Paused = value; } }

        /// <summary>Main-thread time live ageing may spend per frame, in milliseconds, across all items.</summary>
        public double FrameBudgetMilliseconds
        {
            get { return Scheduler.BudgetMilliseconds; }
            set { Scheduler.BudgetMilliseconds = value; frameBudgetMilliseconds = (float)value; }
        }

        /// <summary>Jumps to a day, forwards or back; live surfaces seek to it.</summary>
        public void JumpToDay(double day)
        {
            Timeline.JumpTo(day);
            Shader.SetGlobalFloat(SceneDayProperty, (float)Timeline.Day);
        }

        // Domain reload off: no clock is active when a play session starts (RipeSession).
        internal static void ResetStatics() { Active = null; }

        void Init()
        {
            if (_timeline != null) return;
            _timeline = new AgeingTimeline(startDay, daysPerSecond) { Paused = startPaused };
            _scheduler = new LiveAgeingScheduler(256) { BudgetMilliseconds = frameBudgetMilliseconds };
            _shelves = new LiveShelfDriver { BudgetBytes = System.Math.Max(AgeingShelf.TileBytes, uploadBudgetBytes) };
        }

        void OnEnable()
        {
            Init();
            Active = this;
            Shader.SetGlobalFloat(SceneDayProperty, (float)_timeline.Day);
        }

        void OnDisable()
        {
            if (Active == this) Active = null;
        }

        void Update()
        {
            _timeline.Advance(Time.unscaledDeltaTime);
            Shader.SetGlobalFloat(SceneDayProperty, (float)_timeline.Day);
            _scheduler.Tick(_timeline.Day);
            _shelves.Tick(_timeline.Day);
        }

        void OnDestroy()
        {
            if (_shelves != null) _shelves.Dispose();
        }
    }
}
