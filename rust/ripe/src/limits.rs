//! Resource guards: every input-driven size is checked against these before memory is taken.

/// Upper bounds that turn absurd inputs into [`crate::Error::Limit`] instead of exhausting memory.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Limits {
    /// Most skeleton nodes after spawning. Default value: [`Limits::DEFAULT_MAX_NODES`].
    pub max_nodes: usize,
    /// Deepest spawn recursion (a spawned node spawning...). Default: [`Limits::DEFAULT_MAX_SPAWN_DEPTH`].
    pub max_spawn_depth: usize,
    /// Most marching-cubes cells touched by the sparse field. Default: [`Limits::DEFAULT_MAX_GRID_CELLS`].
    pub max_grid_cells: u64,
    /// Most triangles in any mesh (mesh-a after splitting, mesh-b). Default: [`Limits::DEFAULT_MAX_TRIANGLES`].
    pub max_triangles: u64,
    /// Largest texture edge in texels. Default: [`Limits::DEFAULT_MAX_TEXTURE_SIZE`].
    pub max_texture_size: u32,
}

impl Limits {
    /// Default for [`Limits::max_nodes`].
    pub const DEFAULT_MAX_NODES: usize = 256;
    /// Default for [`Limits::max_spawn_depth`].
    pub const DEFAULT_MAX_SPAWN_DEPTH: usize = 4;
    /// Default for [`Limits::max_grid_cells`].
    pub const DEFAULT_MAX_GRID_CELLS: u64 = 16_000_000;
    /// Default for [`Limits::max_triangles`].
    pub const DEFAULT_MAX_TRIANGLES: u64 = 4_000_000;
    /// Default for [`Limits::max_texture_size`].
    pub const DEFAULT_MAX_TEXTURE_SIZE: u32 = 4096;

    /// These limits with [`Limits::max_nodes`] set to `n` (lyon-style: the struct is
    /// `#[non_exhaustive]`, so callers build it from [`Limits::default`] with these).
    pub const fn with_max_nodes(mut self, n: usize) -> Self {
        self.max_nodes = n;
        self
    }

    /// These limits with [`Limits::max_spawn_depth`] set to `n`.
    pub const fn with_max_spawn_depth(mut self, n: usize) -> Self {
        self.max_spawn_depth = n;
        self
    }

    /// These limits with [`Limits::max_grid_cells`] set to `n`.
    pub const fn with_max_grid_cells(mut self, n: u64) -> Self {
        self.max_grid_cells = n;
        self
    }

    /// These limits with [`Limits::max_triangles`] set to `n`.
    pub const fn with_max_triangles(mut self, n: u64) -> Self {
        self.max_triangles = n;
        self
    }

    /// These limits with [`Limits::max_texture_size`] set to `n` texels.
    pub const fn with_max_texture_size(mut self, n: u32) -> Self {
        self.max_texture_size = n;
        self
    }
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_nodes: Self::DEFAULT_MAX_NODES,
            max_spawn_depth: Self::DEFAULT_MAX_SPAWN_DEPTH,
            max_grid_cells: Self::DEFAULT_MAX_GRID_CELLS,
            max_triangles: Self::DEFAULT_MAX_TRIANGLES,
            max_texture_size: Self::DEFAULT_MAX_TEXTURE_SIZE,
        }
    }
}
