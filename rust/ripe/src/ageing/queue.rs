//! # The front's priority queue: a radix heap (Ahuja, Mehlhorn, Orlin and Tarjan 1990)
//!
//! Dijkstra's algorithm pops keys in non-decreasing order and only pushes keys at least as large
//! as the last one popped, which is what a radix heap needs: entries sit in 33 buckets by the
//! highest bit in which their key differs from the last popped key; popping empties bucket 0
//! and, when it is empty, redistributes the first non-empty bucket around its minimum. Every
//! entry moves at most 32 times, by plain vector pushes, so the queue is exact like a binary
//! heap but cheaper and cache-friendly. Keys are `f32` times mapped to order-preserving `u32`s.
//! Entries of equal key pop in a fixed (LIFO) order, so runs stay deterministic.

/// Maps an `f32` to a `u32` with the same order (negative numbers included).
#[inline]
pub fn ord_bits(t: f32) -> u32 {
    let b = t.to_bits();
    if b & 0x8000_0000 != 0 {
        !b
    } else {
        b | 0x8000_0000
    }
}

/// Inverse of [`ord_bits`].
#[inline]
pub fn from_ord_bits(o: u32) -> f32 {
    f32::from_bits(if o & 0x8000_0000 != 0 {
        o & 0x7fff_ffff
    } else {
        !o
    })
}

/// A monotone priority queue of `(time, texel)`.
#[derive(Debug, Clone)]
pub struct RadixHeap {
    buckets: Vec<Vec<(u32, u32)>>,
    last: u32,
    len: usize,
}

impl Default for RadixHeap {
    fn default() -> Self {
        RadixHeap {
            buckets: (0..33).map(|_| Vec::new()).collect(),
            last: 0,
            len: 0,
        }
    }
}

impl RadixHeap {
    /// Bytes the heap holds: its buckets' capacities.
    pub fn heap_bytes(&self) -> usize {
        self.buckets.capacity() * std::mem::size_of::<Vec<(u32, u32)>>()
            + self
                .buckets
                .iter()
                .map(|b| b.capacity() * std::mem::size_of::<(u32, u32)>())
                .sum::<usize>()
    }

    /// Number of queued entries (stale ones included).
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether nothing is queued.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Removes everything.
    pub fn clear(&mut self) {
        for b in &mut self.buckets {
            b.clear();
        }
        self.last = 0;
        self.len = 0;
    }

    #[inline]
    fn bucket(&self, key: u32) -> usize {
        (32 - (key ^ self.last).leading_zeros()) as usize
    }

    /// Queues `texel` at time `t` and returns the time queued: a time before the last popped
    /// one is queued at that one (the front never goes back in time; callers keep times
    /// monotone and store the returned time).
    #[inline]
    pub fn push(&mut self, t: f32, texel: usize) -> f32 {
        let key = ord_bits(t).max(self.last);
        let b = self.bucket(key);
        self.buckets[b].push((key, texel as u32));
        self.len += 1;
        from_ord_bits(key)
    }

    /// Pops the earliest entry if its time is `≤ limit`.
    #[inline]
    pub fn pop_until(&mut self, limit: f32) -> Option<(f32, usize)> {
        if self.buckets[0].is_empty() {
            let b = self.buckets.iter().position(|b| !b.is_empty())?;
            let min = self.buckets[b].iter().map(|e| e.0).min()?;
            if min > ord_bits(limit) {
                return None;
            }
            self.last = min;
            let moved = std::mem::take(&mut self.buckets[b]);
            for e in &moved {
                let nb = self.bucket(e.0);
                self.buckets[nb].push(*e);
            }
            // Give the emptied bucket its allocation back.
            let mut moved = moved;
            moved.clear();
            if self.buckets[b].is_empty() {
                self.buckets[b] = moved;
            }
        }
        if self.last > ord_bits(limit) {
            return None;
        }
        let (k, i) = self.buckets[0].pop()?;
        self.len -= 1;
        Some((from_ord_bits(k), i as usize))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{self, unit_f32};

    #[test]
    fn pops_in_order_like_a_sort() {
        let mut r = rng::stream(1, "radix", 0);
        let mut q = RadixHeap::default();
        let mut out = Vec::new();
        let mut now = -5.0f32;
        for i in 0..5000 {
            // Monotone pushes: never before the last popped time.
            q.push(now + unit_f32(&mut r) * 3.0, i);
            if i % 3 == 0 {
                while let Some((t, _)) = q.pop_until(now + 0.5) {
                    out.push(t);
                }
                now += 0.4;
            }
        }
        while let Some((t, _)) = q.pop_until(f32::INFINITY) {
            out.push(t);
        }
        assert_eq!(out.len(), 5000);
        assert!(out.windows(2).all(|w| w[0] <= w[1]), "sorted");
        for &t in &[-3.5f32, -0.0, 0.0, 0.25, 7.5, 1e9] {
            assert_eq!(from_ord_bits(ord_bits(t)).to_bits(), t.to_bits());
        }
        assert!(ord_bits(-1.0) < ord_bits(0.0) && ord_bits(0.5) < ord_bits(2.0));
    }

    #[test]
    fn respects_the_limit() {
        let mut q = RadixHeap::default();
        q.push(2.0, 1);
        q.push(1.0, 2);
        assert_eq!(q.pop_until(0.5), None);
        assert_eq!(q.pop_until(1.5), Some((1.0, 2)));
        assert_eq!(q.pop_until(1.5), None);
        q.push(1.2, 3);
        assert_eq!(q.pop_until(3.0), Some((1.2, 3)));
        assert_eq!(q.pop_until(3.0), Some((2.0, 1)));
        assert!(q.is_empty());
    }
}
