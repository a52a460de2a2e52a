#pragma once
// The defaults of a generated sample, in one place: what `fourier_gen` writes into
// packing.json when not told otherwise. Every later stage reads the packing's own values
// (fdem/insert records them: docs/fix_fdem_packing.md), never these.
namespace fdem {

constexpr double kDefaultThickness = 1.0;  // m: the quasi-2D prism (docs/method.md §1)
constexpr double kDefaultDensity = 2650.0; // kg/m³: quartz, the paper's sand grains

}  // namespace fdem
