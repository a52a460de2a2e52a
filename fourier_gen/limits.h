#pragma once
// The magnitudes fourier_gen accepts (docs/reliability.md). Outside them the arithmetic
// (areas ~ x², polar moments ~ x⁴ in doubles) stops being meaningful, or a run would
// exhaust memory, so inputs beyond them are refused with the value instead.
namespace fdem::limits {

// Lengths in metres (contours read from files: in their own unit): r0, radii, box,
// thickness, pixel size, and every |x|, |y| of an input contour.
constexpr double kMaxLength = 1e6;
// Smallest r0 / radius / thickness / contour size (largest extent of its vertices).
constexpr double kMinLength = 1e-9;
// pack --n and cluster --count: 40 times the study's 2500 grains (~1.6 GB of packing
// files at 16 kB per grain).
constexpr int kMaxGrains = 100000;
// analyze --image: width × height.
constexpr double kMaxImagePixels = 1e8;

}  // namespace fdem::limits
