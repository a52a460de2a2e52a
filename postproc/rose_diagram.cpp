#include "postproc/rose_diagram.h"

#include "core/atomic_file.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace fdem {

std::vector<RoseBin> rose_diagram(const ContactList& contacts, const Micromechanics& m,
                                  int n_bins) {
  if (n_bins < 1) throw std::invalid_argument(fmt::format("rose_diagram: {} bins", n_bins));
  const double width = 2.0 * M_PI / n_bins;
  std::vector<RoseBin> bins(n_bins);
  std::vector<double> sum_fn(n_bins, 0.0), sum_ft(n_bins, 0.0);
  for (const Contact& c : contacts) {
    const double fn = c.force.dot(c.normal);
    const double ft = c.force.dot(Eigen::Vector2d(-c.normal.y(), c.normal.x()));
    // Seen from the other body the normal is −n, the tangent −t and the force −f: f^n
    // and f^t are unchanged, only θ moves by π.
    for (double theta : {std::atan2(c.normal.y(), c.normal.x()),
                         std::atan2(-c.normal.y(), -c.normal.x())}) {
      int k = static_cast<int>(std::floor((theta + M_PI) / width));
      k = std::min(std::max(k, 0), n_bins - 1);  // θ = π lands in the last bin
      ++bins[k].n_contacts;
      sum_fn[k] += fn;
      sum_ft[k] += ft;
    }
  }
  const double f0 = m.forces.f0;
  for (int k = 0; k < n_bins; ++k) {
    RoseBin& b = bins[k];
    b.theta_lo = -M_PI + k * width;
    b.theta_hi = b.theta_lo + width;
    b.theta_mid = b.theta_lo + 0.5 * width;
    if (!contacts.empty())
      b.density = b.n_contacts / (2.0 * contacts.size() * width);
    if (b.n_contacts > 0) {
      b.mean_fn = sum_fn[k] / b.n_contacts;
      b.mean_ft = sum_ft[k] / b.n_contacts;
    }
    const double th = b.theta_mid;
    b.density_fit =
        (1.0 + m.fabric.magnitude * std::cos(2.0 * (th - m.fabric.direction))) / (2.0 * M_PI);
    b.fn_fit = f0 * (1.0 + m.forces.normal.magnitude *
                               std::cos(2.0 * (th - m.forces.normal.direction)));
    b.ft_fit = -f0 * m.forces.tangential.magnitude *
               std::sin(2.0 * (th - m.forces.tangential.direction));
  }
  return bins;
}

std::string rose_csv(const std::vector<RoseBin>& bins) {
  std::string text =
      "theta_mid,theta_lo,theta_hi,n_contacts,density,density_fit,mean_fn,fn_fit,mean_ft,"
      "ft_fit\n";
  for (const RoseBin& b : bins)
    text += fmt::format("{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                        b.theta_mid, b.theta_lo, b.theta_hi, b.n_contacts, b.density,
                        b.density_fit, b.mean_fn, b.fn_fit, b.mean_ft, b.ft_fit);
  return text;
}

void write_rose_csv(const std::string& path, const std::vector<RoseBin>& bins) {
  const std::string text = rose_csv(bins);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace fdem
