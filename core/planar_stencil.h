#pragma once
// The bins a neighbour-list build needs to visit for a sample one layer of atoms thick
// (fix fdem/neighbor_trigger, docs/fix_fdem_neighbor_trigger.md).
//
// LAMMPS bins the atoms in 3D and, for every atom, walks a stencil of bin offsets around
// its own bin, k·mbiny·mbinx + j·mbinx + i for the steps (i, j, k) within the cutoff. In a
// quasi-2D sample every atom has the same z and so the same z bin: the bins of every
// step k ≠ 0 are empty, and the walk over them (four fifths of the stencil when the
// cutoff spans two bins) finds nothing. Dropping those offsets leaves the bins that hold
// atoms in the order the build visits them: the same neighbours in the same order.

namespace fdem {

// Keeps, in their order, the offsets of `offsets[0..n)` whose z step k is 0 and returns
// how many there are. `mbinx`, `mbiny`: the x and y extents of the bin grid, ghost bins
// included. An offset decodes uniquely when its in-plane part |j·mbinx + i| is below
// mbinx·mbiny / 2, which a stencil's |i| ≤ sx, |j| ≤ sy satisfy on any grid LAMMPS makes
// (it pads each side by sx + 1, sy + 1 bins).
int keep_in_plane_offsets(int* offsets, int n, int mbinx, int mbiny);

}  // namespace fdem
