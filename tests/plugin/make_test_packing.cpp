// fdem_make_test_packing DIR [NX NY SEED]: writes a dimer-lattice packing folder
// (test_packing.h) for the plugin tests and for trying the input scripts by hand.
#include "test_packing.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 5) {
    std::fprintf(stderr, "usage: %s DIR [NX NY SEED]\n", argv[0]);
    return 2;
  }
  fdem::test::DimerLattice lattice;
  if (argc == 5) {
    lattice.nx = std::atoi(argv[2]);
    lattice.ny = std::atoi(argv[3]);
    lattice.seed = static_cast<unsigned>(std::atoi(argv[4]));
  }
  const int n = fdem::test::write_dimer_packing(argv[1], lattice);
  std::printf("%d grains written to %s\n", n, argv[1]);
  return 0;
}
