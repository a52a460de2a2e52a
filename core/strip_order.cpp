#include "core/strip_order.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fdem {

std::vector<int> strip_order(const std::vector<Eigen::Vector2d>& points, double y_lo,
                             double strip) {
  const int n = static_cast<int>(points.size());
  std::vector<double> row(n);
  for (int k = 0; k < n; ++k) row[k] = std::floor((points[k].y() - y_lo) / strip);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (row[a] != row[b]) return row[a] < row[b];
    if (points[a].x() != points[b].x()) return points[a].x() < points[b].x();
    return a < b;
  });
  return order;
}

}  // namespace fdem
