#pragma once
// Strains of the periodic cell against a reference cell: the one definition of ε_a and
// ε_v used by fix fdem/biaxial and compute fdem/stress (docs/method.md "Biaxial test").
// Compression positive; the axial direction is y.
namespace fdem {

struct CellStrain {
  double axial = 0.0;       // ε_a = 1 − Ly/Ly0
  double volumetric = 0.0;  // ε_v = 1 − (Lx·Ly)/(Lx0·Ly0) (areal strain of the cell)
};

// Strains of the cell Lx × Ly against the reference cell Lx0 × Ly0 (all > 0).
CellStrain cell_strain(double lx, double ly, double lx0, double ly0);

}  // namespace fdem
