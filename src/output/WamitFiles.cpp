// WAMIT .1/.3/.hst writer and reader (output/ExchangeFiles.hpp).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/Constants.hpp"
#include "core/Errors.hpp"
#include "output/ExchangeFiles.hpp"
#include "output/TextFile.hpp"

namespace monotower {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Ten significant digits: the round trip keeps the database to 5e-10 relative.
std::string number(double v) { return fmt::format("{:17.9E}", v); }

ExchangeDof wamit_dof(int index) {
  ExchangeDof d;
  d.wamit = index;
  d.rotation = index >= 4 && index <= 6;
  d.name =
      index <= 6 ? rigid_dof_names()[static_cast<std::size_t>(index - 1)] : fmt::format("mode_{}", index);
  return d;
}

// The numbers of line `ln`; false for a blank line or WAMIT's optional text header (NUMHDR = 1, line 1).
// Text anywhere else is bad input.
bool numeric_row(const std::string& line, int ln, const std::string& file, const std::string& layout,
                 std::vector<double>& v) {
  std::istringstream ss(line);
  v.clear();
  double x;
  while (ss >> x) v.push_back(x);
  ss.clear();
  std::string rest;
  ss >> rest;
  if (v.empty() && (rest.empty() || ln == 1)) return false;
  if (!rest.empty()) throw InputError(file, fmt::format("line {}", ln), "\"" + line + "\"", "need " + layout);
  return true;
}

}  // namespace

// Periods with 15 digits: the frequency read back is the exported one to 1e-15 (a coefficient read back is
// compared at the same omega, not one 5e-10 away).
std::string wamit_period(double omega) {
  const double per = omega == 0 ? -1.0 : std::isinf(omega) ? 0.0 : 2 * kPi / omega;
  return fmt::format("{:22.14E}", per);
}

std::vector<std::string> write_wamit(const ExchangeTable& t, const std::string& root, double ulen) {
  const WamitScale s{t.rho, t.g, ulen};
  const auto n = static_cast<Eigen::Index>(t.dofs.size());
  std::string one, three, hst;
  auto limit = [&](const Eigen::MatrixXd& A, double omega) {
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        if (A(i, j) != 0 && !std::isnan(A(i, j)))  // NaN: A33(0) is not defined (ExchangeTable.hpp)
          one += fmt::format("{} {:5d} {:5d} {}\n", wamit_period(omega), t.dofs[i].wamit, t.dofs[j].wamit,
                             number(A(i, j) / s.added_mass(t.dofs[i], t.dofs[j])));
  };
  limit(t.added_mass_zero, 0.0);
  limit(t.added_mass_infinity, std::numeric_limits<double>::infinity());
  for (std::size_t k = t.omega.size(); k-- > 0;) {  // descending period
    const double w = t.omega[k];
    const std::string per = wamit_period(w);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        const double a = t.added_mass[k](i, j), b = t.damping[k](i, j);
        if (a == 0 && b == 0) continue;
        one += fmt::format("{} {:5d} {:5d} {} {}\n", per, t.dofs[i].wamit, t.dofs[j].wamit,
                           number(a / s.added_mass(t.dofs[i], t.dofs[j])),
                           number(b / s.damping(t.dofs[i], t.dofs[j], w)));
      }
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::complex<double> x = std::conj(t.excitation[k](i)) / s.force(t.dofs[i]);  // e^{+i omega t}
      three += fmt::format("{} {} {:5d} {} {} {} {}\n", per, number(0.0), t.dofs[i].wamit,
                           number(std::abs(x)), number(std::arg(x) * 180.0 / kPi + 0.0),
                           number(x.real() + 0.0), number(x.imag() + 0.0));
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      hst += fmt::format("{:5d} {:5d} {}\n", t.dofs[i].wamit, t.dofs[j].wamit,
                         number(t.hydrostatic(i, j) / s.stiffness(t.dofs[i], t.dofs[j])));
  const std::vector<std::string> paths{root + ".1", root + ".3", root + ".hst"};
  write_text_atomically(paths[0], one, "-o");
  write_text_atomically(paths[1], three, "-o");
  write_text_atomically(paths[2], hst, "-o");
  return paths;
}

ForeignHydro read_wamit(const std::string& path, double rho, double g, double ulen) {
  std::string root = path;
  for (const char* ext : {".1", ".3"})
    if (root.size() > 2 && root.compare(root.size() - 2, 2, ext) == 0) root = root.substr(0, root.size() - 2);
  const WamitScale s{rho, g, ulen};
  ForeignHydro f;
  f.format = "wamit";
  f.source = root + ".1";
  std::ifstream in1(root + ".1");
  if (!in1) throw InputError(root + ".1", "(file)", root + ".1", "cannot be read (WAMIT .1 expected)");
  struct Entry {
    int i, j;
    double a, b;
  };
  std::map<double, std::vector<Entry>> rows;  // by omega (0 and inf included)
  int nmax = 0;
  std::string line;
  std::vector<double> v;
  for (int ln = 1; std::getline(in1, line); ++ln) {
    if (!numeric_row(line, ln, root + ".1", "PER I J Abar [Bbar] (WAMIT .1)", v)) continue;
    if (!(v.size() == 4 || v.size() == 5) || v[1] < 1 || v[2] < 1 || v[1] > 10000 || v[2] > 10000)
      throw InputError(root + ".1", fmt::format("line {}", ln), "\"" + line + "\"",
                       "need PER I J Abar [Bbar] (WAMIT .1)");
    const double w = v[0] < 0 ? 0.0 : v[0] == 0 ? std::numeric_limits<double>::infinity() : 2 * kPi / v[0];
    rows[w].push_back({int(v[1]), int(v[2]), v[3], v.size() == 5 ? v[4] : 0.0});
    nmax = std::max({nmax, int(v[1]), int(v[2])});
  }
  // The .3 rows of heading 0 (its DOFs count too: .1 leaves out DOFs whose coefficients are all 0).
  struct Row3 {
    int line, i;
    double omega;
    std::complex<double> x;
  };
  std::vector<Row3> rows3;
  std::ifstream in3(root + ".3");
  for (int ln = 1; in3 && std::getline(in3, line); ++ln) {
    if (!numeric_row(line, ln, root + ".3", "PER BETA I |X| phase Re Im (WAMIT .3)", v)) continue;
    if (v.size() != 7 || v[2] < 1 || v[2] > 10000)
      throw InputError(root + ".3", fmt::format("line {}", ln), "\"" + line + "\"",
                       "need PER BETA I |X| phase Re Im (WAMIT .3)");
    if (std::abs(v[1]) > 1e-9 || v[0] <= 0) continue;  // heading 0 only
    rows3.push_back({ln, int(v[2]), 2 * kPi / v[0], {v[5], v[6]}});
    nmax = std::max(nmax, int(v[2]));
  }
  for (int k = 1; k <= nmax; ++k) f.dof_names.push_back(wamit_dof(k).name);
  const Eigen::MatrixXd nan = Eigen::MatrixXd::Constant(nmax, nmax, kNan);
  for (const auto& [w, entries] : rows) {
    Eigen::MatrixXd A = nan, B = nan;
    for (const Entry& e : entries) {
      const ExchangeDof di = wamit_dof(e.i), dj = wamit_dof(e.j);
      A(e.i - 1, e.j - 1) = e.a * s.added_mass(di, dj);
      if (w > 0 && std::isfinite(w)) B(e.i - 1, e.j - 1) = e.b * s.damping(di, dj, w);
    }
    if (w == 0) {
      f.added_mass_zero = A;
    } else if (std::isinf(w)) {
      f.added_mass_infinity = A;
    } else {
      f.omega.push_back(w);
      f.added_mass.push_back(A);
      f.damping.push_back(B);
    }
  }
  if (!rows3.empty()) {
    f.source += ", " + root + ".3";
    f.excitation.assign(f.omega.size(), Eigen::VectorXcd::Constant(nmax, std::complex<double>(kNan, kNan)));
    for (const Row3& e : rows3) {
      std::size_t k = 0;
      while (k < f.omega.size() && std::abs(f.omega[k] - e.omega) > 1e-12 * e.omega) ++k;
      if (k == f.omega.size())
        throw InputError(root + ".3", fmt::format("line {}", e.line), fmt::format("omega = {}", e.omega),
                         "a period that " + root + ".1 does not have (both files of one run)");
      f.excitation[k](e.i - 1) = std::conj(e.x) * s.force(wamit_dof(e.i));  // to e^{-i omega t}
    }
  }
  return f;
}

}  // namespace monotower
