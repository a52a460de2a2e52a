// Figure 2's panel titles count the ODEC circles in words that agree with the number:
// the disc (D3 = 0, one circle) was titled "(a) D_3 = 0.00  (1 circles)".
#include "fourier_gen/figure_grains.h"

#include <gtest/gtest.h>

TEST(FigureTitles, OneCircleIsSingular) {
  fdem::FigureGrain g{"(a) D_3 = 0.00", {}, {}};
  g.circles.resize(1);
  EXPECT_EQ(fdem::panel_title(g), "(a) D_3 = 0.00  (1 circle)");
  g.circles.resize(12);
  EXPECT_EQ(fdem::panel_title(g), "(a) D_3 = 0.00  (12 circles)");
}
