// The live-ageing scheduler: a hard cap on the main-thread time live ageing spends per frame,
// across all items, with an order that never starves one.
//
// Policy, each Tick (one frame):
//   1. Candidates: the items whose NeedsUpdate is true. An item out of view (ScreenShare 0, see
//      ILiveAgeingPriority) is a candidate only every OutOfViewPeriod-th frame (staggered by
//      index) until it has waited MaxWaitFrames; items that are not ILiveAgeingPriority count as
//      in view with share 1.
//   2. Order: items that have waited MaxWaitFrames or more first, longest wait first; then by
//      score (ScreenShare + MinPriority) · (1 + frames waited), highest first (ties by index). So
//      large items go first and a waiting item's rank grows.
//   3. Cap: an item is updated only if the time spent so far plus its predicted cost fits in the
//      budget; one that does not fit is skipped (a cheaper one later in the order may fit). The
//      prediction is the item's mean cost (an exponential moving average, 1/8; before its first
//      update the mean over all items) times 1 + 2r, r the mean relative error of those means
//      over all updates (1/8 as well; 0.5 at the start), as TCP's round-trip estimate adds twice
//      its deviation; an update of unknown cost (the very first) runs only as the frame's first.
//   4. Progress: the first item of the order, if it has waited MaxWaitFrames, is updated even
//      when its prediction alone exceeds the budget (an update dearer than the budget would
//      otherwise never run); such frames, and any frame whose updates cost more than predicted,
//      exceed the cap and are counted (Overruns).
// Rule 4 updates at least one overdue item every frame, so with n items none waits more than
// MaxWaitFrames + n frames after it first needed an update. When the work needs more than
// MaxWaitFrames frames' budgets to serve every item once, every item becomes overdue and the
// order is by wait alone (round-robin): size and view then no longer change how often. The cap holds in every frame except
// those of rule 4 and mispredictions: at the 99th percentile when updates cost what they cost
// before (tested with a fake clock). No managed allocation per tick: pre-sized arrays, items
// called through interfaces.

using System;
using System.Diagnostics;

namespace Ripe
{
    /// <summary>One item the scheduler can update (an ageing surface in live mode).</summary>
    public interface ILiveAgeingItem
    {
        /// <summary>Whether the item shows another day than <paramref name="sceneDay"/> implies
        /// (so an update would change it).</summary>
        bool NeedsUpdate(double sceneDay);

        /// <summary>Brings the item to <paramref name="sceneDay"/>: native step or seek, then the
        /// upload of what changed.</summary>
        void UpdateTo(double sceneDay);
    }

    /// <summary>An item that says how much it matters now (optional: items without it count as
    /// in view with share 1).</summary>
    public interface ILiveAgeingPriority
    {
        /// <summary>The item's share of the screen, 0 to 1 (0 = out of view: updated less often
        /// and last; larger values count as 1, NaN as 0).</summary>
        float ScreenShare { get; }
    }

    /// <summary>A source of monotonic time stamps (Stopwatch ticks in production; a fake in tests).</summary>
    public interface ITimeSource
    {
        /// <summary>The current time stamp.</summary>
        long Now();

        /// <summary>Time stamps per second.</summary>
        long Frequency { get; }
    }

    /// <summary>Stopwatch time stamps.</summary>
    public sealed class StopwatchTimeSource : ITimeSource
    {
        /// <summary>The shared instance.</summary>
        public static readonly StopwatchTimeSource Instance = new StopwatchTimeSource();

        /// <inheritdoc />
        public long Now() { return Stopwatch.GetTimestamp(); }

        /// <inheritdoc />
        public long Frequency { get { return Stopwatch.Frequency; } }
    }

    /// <summary>Live-ageing updates under a hard per-frame cap of main-thread time, largest
    /// items first, none starved (the policy is in the file's header).</summary>
    public sealed class LiveAgeingScheduler
    {
        /// <summary>The default budget: 0.5 ms per frame.</summary>
        public const double DefaultBudgetMilliseconds = 0.5;
        /// <summary>Items out of view are candidates every this many frames.</summary>
        public const int OutOfViewPeriod = 8;
        /// <summary>An item that has waited this many frames goes before any that waited less
        /// (half a second at 72 Hz).</summary>
        public const int MaxWaitFrames = 36;
        /// <summary>The share every item has on top of its own, so that waiting raises any item's rank.</summary>
        public const double MinPriority = 1.0 / 64.0;
        const double Alpha = 0.125;

        ILiveAgeingItem[] _items;
        long[] _waitSince; // frame it began to need an update, or -1
        double[] _cost; // per item: mean cost in ticks (-1: unknown)
        double[] _keys;
        int[] _order;
        int _count;
        long _frame;
        double _meanCost = -1, _ratio = 0.5;
        readonly ITimeSource _time;
        double _budgetMs;

        /// <summary>A scheduler with room for <paramref name="capacity"/> items before it grows.</summary>
        public LiveAgeingScheduler(int capacity = 256, ITimeSource time = null)
        {
            if (capacity < 1) throw new ArgumentOutOfRangeException(nameof(capacity), capacity, "capacity is at least 1");
            Allocate(capacity);
            _time = time ?? StopwatchTimeSource.Instance;
            BudgetMilliseconds = DefaultBudgetMilliseconds;
        }

        void Allocate(int capacity)
        {
            Array.Resize(ref _items, capacity);
            Array.Resize(ref _waitSince, capacity);
            Array.Resize(ref _cost, capacity);
            Array.Resize(ref _keys, capacity);
            Array.Resize(ref _order, capacity);
        }

        /// <summary>The hard cap: main-thread time to spend per Tick at most, in milliseconds
        /// (more than 0). Default value: 0.5.</summary>
        public double BudgetMilliseconds
        {
            get { return _budgetMs; }
            set
            {
                if (!(value > 0) || double.IsInfinity(value))
                    throw new ArgumentOutOfRangeException(nameof(BudgetMilliseconds), value, "the budget is a positive, finite number of milliseconds");
                _budgetMs = value;
            }
        }

        /// <summary>Items registered.</summary>
        public int Count { get { return _count; } }

        /// <summary>Items updated by the last Tick.</summary>
        public int LastUpdated { get; private set; }

        /// <summary>Time the last Tick spent, in milliseconds.</summary>
        public double LastMilliseconds { get; private set; }

        /// <summary>Ticks that spent more than the budget (an overdue update dearer than the
        /// budget, or updates that cost more than predicted).</summary>
        public long Overruns { get; private set; }

        /// <summary>The most frames an item waited before an update, over every Tick so far.</summary>
        public long LongestWaitFrames { get; private set; }

        /// <summary>Ticks so far.</summary>
        public long Frame { get { return _frame; } }

        /// <summary>Registers an item (once).</summary>
        public void Add(ILiveAgeingItem item)
        {
            if (item == null) throw new ArgumentNullException(nameof(item));
            if (IndexOf(item) >= 0) return;
            if (_count == _items.Length) Allocate(_items.Length * 2);
            _items[_count] = item;
            _waitSince[_count] = -1;
            _cost[_count] = -1;
            _count++;
        }

        /// <summary>Unregisters an item; false when it was not registered.</summary>
        public bool Remove(ILiveAgeingItem item)
        {
            int i = IndexOf(item);
            if (i < 0) return false;
            int tail = _count - i - 1;
            Array.Copy(_items, i + 1, _items, i, tail);
            Array.Copy(_waitSince, i + 1, _waitSince, i, tail);
            Array.Copy(_cost, i + 1, _cost, i, tail);
            _count--;
            _items[_count] = null;
            return true;
        }

        /// <summary>The predicted cost of item <paramref name="index"/>'s next update in
        /// milliseconds (its mean cost × (1 + 2 × the mean relative error)), or -1 before any update.</summary>
        public double PredictedMilliseconds(int index)
        {
            if (index < 0 || index >= _count) throw new ArgumentOutOfRangeException(nameof(index), index, "an item index is in [0, Count)");
            double p = Predicted(index);
            return p < 0 ? -1 : p * 1e3 / _time.Frequency;
        }

        double Predicted(int i)
        {
            double mean = _cost[i] >= 0 ? _cost[i] : _meanCost;
            return mean >= 0 ? mean * (1 + 2 * _ratio) : -1;
        }

        /// <summary>One frame: updates the candidates in order while they fit in the budget (see
        /// the policy in the file's header); returns how many it updated.</summary>
        public int Tick(double sceneDay)
        {
            long start = _time.Now();
            _frame++;
            double cap = _budgetMs * 1e-3 * _time.Frequency;
            // 1–2: candidates and their order.
            int n = 0;
            for (int i = 0; i < _count; i++)
            {
                ILiveAgeingItem item = _items[i];
                if (!item.NeedsUpdate(sceneDay)) { _waitSince[i] = -1; continue; }
                if (_waitSince[i] < 0) _waitSince[i] = _frame;
                long waited = _frame - _waitSince[i];
                var prio = item as ILiveAgeingPriority;
                double share = prio != null ? prio.ScreenShare : 1.0;
                if (!(share > 0)) share = 0; // NaN and negatives: out of view
                else if (share > 1) share = 1;
                bool overdue = waited >= MaxWaitFrames;
                if (share == 0 && !overdue && (_frame + i) % OutOfViewPeriod != 0) continue;
                // Ascending keys: overdue first (longest wait first), then by score (at most
                // 1.02 · MaxWaitFrames); ties by index.
                double key = (overdue ? -(1e6 + waited) : -((share + MinPriority) * (1 + waited))) + i * 1e-7;
                _keys[n] = key;
                _order[n] = i;
                n++;
            }
            Array.Sort<double, int>(_keys, _order, 0, n);
            // 3–4: update what fits.
            int updated = 0;
            for (int j = 0; j < n; j++)
            {
                int i = _order[j];
                long waited = _frame - _waitSince[i];
                double predicted = Predicted(i);
                double spent = _time.Now() - start;
                bool fits = predicted < 0 ? updated == 0 : spent + predicted <= cap;
                bool forced = j == 0 && waited >= MaxWaitFrames;
                if (!fits && !forced) continue;
                long before = _time.Now();
                _items[i].UpdateTo(sceneDay);
                double cost = _time.Now() - before;
                Learn(i, cost);
                if (waited > LongestWaitFrames) LongestWaitFrames = waited;
                _waitSince[i] = -1;
                updated++;
            }
            long end = _time.Now();
            if (end - start > cap) Overruns++;
            LastUpdated = updated;
            LastMilliseconds = (end - start) * 1e3 / _time.Frequency;
            return updated;
        }

        // The means and the relative error of the mean that predicted this cost.
        void Learn(int i, double cost)
        {
            double mean = _cost[i] >= 0 ? _cost[i] : _meanCost;
            if (mean > 0) _ratio += (Math.Abs(cost - mean) / mean - _ratio) * Alpha;
            _cost[i] = _cost[i] < 0 ? cost : _cost[i] + (cost - _cost[i]) * Alpha;
            _meanCost = _meanCost < 0 ? cost : _meanCost + (cost - _meanCost) * Alpha;
        }

        private int IndexOf(ILiveAgeingItem item)
        {
            for (int i = 0; i < _count; i++)
                if (ReferenceEquals(_items[i], item)) return i;
            return -1;
        }
    }
}
