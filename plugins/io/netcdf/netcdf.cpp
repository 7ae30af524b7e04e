// Result writer: a NetCDF-4 dataset laid out as Capytaine's assemble_dataset()
// after separate_complex_values(), so that a Capytaine user's xarray scripts
// read it unchanged (docs/results.md, "NetCDF"). Complex amplitudes are
// converted to Capytaine's convention, time dependence e^{-i omega t}: the
// complex conjugates of HydRA's (docs/conventions.md).
#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "hydra/bem/waves.hpp"
#include "hydra/error.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/version.hpp"

namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Capytaine's rigid-body dof names; for several bodies the names Capytaine
// gives the dofs of joined bodies, "hull__Surge".
std::vector<std::string> dof_names(const hydra::RunResults& r) {
  static const char* rigid[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  std::vector<std::string> names;
  for (const auto& b : r.bodies)
    for (const char* d : rigid) names.push_back(r.bodies.size() == 1 ? std::string(d) : b.name + "__" + d);
  return names;
}

// One open dataset; every call checked, errors name the file.
class Dataset {
 public:
  explicit Dataset(fs::path file) : file_(std::move(file)) {
    check(nc_create(file_.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_), "cannot create");
  }
  ~Dataset() {
    if (id_ >= 0) nc_close(id_);
  }
  Dataset(const Dataset&) = delete;
  Dataset& operator=(const Dataset&) = delete;

  void close() {
    const int status = nc_close(id_);
    id_ = -1;
    check(status, "cannot finish writing (disk full?)");
  }
  int dimension(const std::string& name, std::size_t length) {
    int dim = 0;
    check(nc_def_dim(id_, name.c_str(), length, &dim), "dimension " + name);
    return dim;
  }
  int variable(const std::string& name, nc_type type, const std::vector<int>& dims) {
    int var = 0;
    check(nc_def_var(id_, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &var), "variable " + name);
    return var;
  }
  void text(int var, const std::string& name, const std::string& value) {
    check(nc_put_att_text(id_, var, name.c_str(), value.size(), value.c_str()), "attribute " + name);
  }
  void real(int var, const std::string& name, double value) {
    check(nc_put_att_double(id_, var, name.c_str(), NC_DOUBLE, 1, &value), "attribute " + name);
  }
  void put(int var, const std::vector<double>& values) { check(nc_put_var_double(id_, var, values.data()), "values"); }
  void put(int var, const std::vector<std::string>& values) {
    std::vector<const char*> p;
    for (const auto& v : values) p.push_back(v.c_str());
    check(nc_put_var_string(id_, var, p.data()), "strings");
  }

 private:
  void check(int status, const std::string& what) const {
    if (status != NC_NOERR)
      throw hydra::Error(fmt::format("{}: netCDF: {}: {}", file_.string(), what, nc_strerror(status)));
  }
  fs::path file_;
  int id_ = -1;
};

// A double coordinate variable along its own dimension (or along `dim`).
int coordinate(Dataset& ds, const std::string& name, int dim, const std::vector<double>& values,
               const std::string& long_name, const std::string& units) {
  const int var = ds.variable(name, NC_DOUBLE, {dim});
  ds.text(var, "long_name", long_name);
  if (!units.empty()) ds.text(var, "units", units);
  ds.put(var, values);
  return var;
}

int string_coordinate(Dataset& ds, const std::string& name, int dim, const std::vector<std::string>& values,
                      const std::string& long_name) {
  const int var = ds.variable(name, NC_STRING, {dim});
  if (!long_name.empty()) ds.text(var, "long_name", long_name);
  ds.put(var, values);
  return var;
}

// A data variable with the scalar coordinates g, rho, water_depth attached
// (xarray's "coordinates" attribute: they come back as Capytaine's scalar coords).
void data_variable(Dataset& ds, const std::string& name, const std::vector<int>& dims,
                   const std::vector<double>& values, const std::string& long_name) {
  const int var = ds.variable(name, NC_DOUBLE, dims);
  ds.text(var, "long_name", long_name);
  ds.text(var, "coordinates", "g rho water_depth");
  ds.put(var, values);
}

// The frequencies of one Green function, in run order.
std::vector<const hydra::FrequencyResults*> frequencies_of(const hydra::RunResults& r, const std::string& green) {
  std::vector<const hydra::FrequencyResults*> out;
  for (const auto& f : r.frequencies)
    if (f.green == green) out.push_back(&f);
  return out;
}

// 6B x 6B matrices per frequency as (omega, radiating_dof, influenced_dof):
// HydRA's M(i, j) is the force on dof i by the motion of dof j.
template <class Get>
std::vector<double> radiation_array(const std::vector<const hydra::FrequencyResults*>& fs, std::size_t n, Get get) {
  std::vector<double> v;
  for (const auto* f : fs)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) v.push_back(get(*f)(i, j));
  return v;
}

// 6B x headings complex matrices as (complex, omega, wave_direction, dof),
// conjugated into e^{-i omega t}; NaN at the limiting frequencies (no columns).
template <class Get>
std::vector<double> wave_array(const std::vector<const hydra::FrequencyResults*>& fs, std::size_t headings,
                               std::size_t n, Get get) {
  std::vector<double> v;
  for (int part = 0; part < 2; ++part)
    for (const auto* f : fs) {
      const Eigen::MatrixXcd& m = get(*f);
      for (std::size_t h = 0; h < headings; ++h)
        for (std::size_t d = 0; d < n; ++d) {
          if (m.cols() == 0) {
            v.push_back(kNaN);
            continue;
          }
          const std::complex<double> capytaine = std::conj(m(d, h));
          v.push_back(part == 0 ? capytaine.real() : capytaine.imag());
        }
    }
  return v;
}

// Block-diagonal 6B x 6B of the bodies' hydrostatic matrices as (influenced_dof, radiating_dof).
template <class Get>
std::vector<double> body_matrix(const hydra::RunResults& r, Get get) {
  const std::size_t n = 6 * r.bodies.size();
  std::vector<double> v(n * n, 0.0);
  for (std::size_t b = 0; b < r.bodies.size(); ++b)
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < 6; ++j) v[(6 * b + i) * n + 6 * b + j] = get(r.bodies[b].hydrostatics)(i, j);
  return v;
}

// Mean drift totals of each method as (omega, wave_direction, influenced_dof);
// NaN where the method gives no value (a dof it does not compute, the
// limiting frequencies).
std::map<std::string, std::vector<double>> drift_arrays(const hydra::RunResults& r, const std::string& green,
                                                        const std::vector<const hydra::FrequencyResults*>& fs) {
  const std::size_t H = r.headings_deg.size(), n = 6 * r.bodies.size();
  std::map<std::string, std::vector<double>> out;
  for (const auto& d : r.drift) {
    if (d.green != green || d.term != "total") continue;
    const auto f = std::find_if(fs.begin(), fs.end(), [&](const auto* x) { return x->omega == d.omega; });
    const auto h = std::find(r.headings_deg.begin(), r.headings_deg.end(), d.heading_deg);
    if (f == fs.end() || h == r.headings_deg.end()) continue;
    auto& v = out[d.method];
    if (v.empty()) v.assign(fs.size() * H * n, kNaN);
    const auto fi = static_cast<std::size_t>(f - fs.begin()), hi = static_cast<std::size_t>(h - r.headings_deg.begin());
    v[(fi * H + hi) * n + 6 * static_cast<std::size_t>(d.body) + static_cast<std::size_t>(d.dof)] = d.value;
  }
  return out;
}

void global_attributes(Dataset& ds, const hydra::RunResults& r, const std::string& green) {
  ds.text(NC_GLOBAL, "title", r.name);
  ds.text(NC_GLOBAL, "source", std::string("HydRA ") + hydra::kVersion);
  if (!green.empty()) ds.text(NC_GLOBAL, "green_function", green);
  ds.text(NC_GLOBAL, "convention",
          "Capytaine: complex amplitudes X of x(t) = Re{X exp(-i omega t)} (the complex conjugates of HydRA's and "
          "WAMIT's exp(+i omega t) amplitudes), split along dimension 'complex' (re, im) as Capytaine's "
          "separate_complex_values(); wave_direction in rad, the direction the waves travel to, from +x "
          "anticlockwise; per unit wave amplitude, SI units, moments and rotations about each body's reference "
          "point; drift per unit amplitude squared");
  ds.text(NC_GLOBAL, "limiting_frequencies",
          "omega = 0 and inf have added mass and radiation damping (0) only: forces, RAO and drift are NaN there");
  ds.real(NC_GLOBAL, "g", r.environment.g);
  ds.real(NC_GLOBAL, "rho", r.environment.rho);
  ds.real(NC_GLOBAL, "water_depth", r.environment.depth);
}

void scalar_coordinates(Dataset& ds, const hydra::Environment& env) {
  for (const auto& [name, value, units] : {std::tuple{"g", env.g, "m/s^2"}, std::tuple{"rho", env.rho, "kg/m^3"},
                                           std::tuple{"water_depth", env.depth, "m"}}) {
    const int var = ds.variable(name, NC_DOUBLE, {});
    ds.text(var, "units", units);
    ds.put(var, std::vector<double>{value});
  }
}

// The frequency coordinates Capytaine's datasets carry along omega.
void frequency_coordinates(Dataset& ds, int omega_dim, const std::vector<const hydra::FrequencyResults*>& fs,
                           const hydra::Environment& env) {
  std::vector<double> omega, period, k, wavelength;
  for (const auto* f : fs) {
    omega.push_back(f->omega);
    period.push_back(2.0 * std::numbers::pi / f->omega);  // inf at omega = 0, 0 at infinity
    k.push_back(hydra::wavenumber(f->omega, env));
    wavelength.push_back(2.0 * std::numbers::pi / k.back());
  }
  coordinate(ds, "omega", omega_dim, omega, "Radial frequency", "rad/s");
  coordinate(ds, "period", omega_dim, period, "Period", "s");
  coordinate(ds, "wavenumber", omega_dim, k, "Wave number", "rad/m");
  coordinate(ds, "wavelength", omega_dim, wavelength, "Wave length", "m");
}

void write_dataset(const hydra::RunResults& r, const std::string& green, const fs::path& file) {
  const auto fs = frequencies_of(r, green);
  const auto dofs = dof_names(r);
  const std::size_t n = dofs.size(), H = r.headings_deg.size();
  Dataset ds(file);
  global_attributes(ds, r, green);
  scalar_coordinates(ds, r.environment);
  const int radiating = ds.dimension("radiating_dof", n), influenced = ds.dimension("influenced_dof", n);
  string_coordinate(ds, "radiating_dof", radiating, dofs, "Radiating DOF");
  string_coordinate(ds, "influenced_dof", influenced, dofs, "Influenced DOF");
  data_variable(ds, "inertia_matrix", {influenced, radiating},
                body_matrix(r, [](const auto& h) { return h.mass_matrix; }), "Inertia matrix");
  data_variable(ds, "hydrostatic_stiffness", {influenced, radiating},
                body_matrix(r, [](const auto& h) { return h.restoring; }), "Hydrostatic stiffness");
  if (!fs.empty()) {  // a netCDF dimension of length 0 would be unlimited: left out
    const int omega = ds.dimension("omega", fs.size());
    frequency_coordinates(ds, omega, fs, r.environment);
    data_variable(ds, "added_mass", {omega, radiating, influenced},
                  radiation_array(fs, n, [](const auto& f) { return f.added_mass; }), "Added mass");
    data_variable(ds, "radiation_damping", {omega, radiating, influenced},
                  radiation_array(fs, n, [](const auto& f) { return f.damping; }), "Radiation damping");
    if (H > 0) {
      const int direction = ds.dimension("wave_direction", H), complex = ds.dimension("complex", 2);
      std::vector<double> beta;
      for (double deg : r.headings_deg) beta.push_back(deg * std::numbers::pi / 180.0);
      coordinate(ds, "wave_direction", direction, beta, "Wave direction", "rad");
      string_coordinate(ds, "complex", complex, {"re", "im"}, "");
      const std::vector<int> force_dims{complex, omega, direction, influenced};
      data_variable(ds, "Froude_Krylov_force", force_dims,
                    wave_array(fs, H, n, [](const auto& f) -> const Eigen::MatrixXcd& { return f.froude_krylov; }),
                    "Froude Krylov force");
      data_variable(ds, "diffraction_force", force_dims,
                    wave_array(fs, H, n, [](const auto& f) -> const Eigen::MatrixXcd& { return f.diffraction; }),
                    "Diffraction force");
      data_variable(ds, "excitation_force", force_dims,
                    wave_array(fs, H, n, [](const auto& f) -> const Eigen::MatrixXcd& { return f.excitation; }),
                    "Excitation force");
      data_variable(ds, "RAO", {complex, omega, direction, radiating},
                    wave_array(fs, H, n, [](const auto& f) -> const Eigen::MatrixXcd& { return f.rao; }),
                    "Response Amplitude Operator");
      for (const auto& [method, values] : drift_arrays(r, green, fs))
        data_variable(ds, "drift_force_" + method, {omega, direction, influenced}, values,
                      "Mean drift force (" + method + ")");
    }
  }
  ds.close();
}

class NetcdfWriter final : public hydra::ResultWriter {
 public:
  // One dataset per Green function: NAME.nc for the first, NAME_GREEN.nc for the others.
  void write(const hydra::RunResults& results, const fs::path& directory) const override {
    std::vector<std::string> greens;
    for (const auto& f : results.frequencies)
      if (std::find(greens.begin(), greens.end(), f.green) == greens.end()) greens.push_back(f.green);
    if (greens.empty()) greens.push_back("");
    for (std::size_t g = 0; g < greens.size(); ++g)
      write_dataset(results, greens[g], directory / (results.name + (g == 0 ? "" : "_" + greens[g]) + ".nc"));
  }
};

}  // namespace

HYDRA_PLUGIN({.name = "netcdf",
              .version = "1.0.0",
              .summary = "NetCDF-4 dataset laid out as Capytaine's (xarray: xr.open_dataset; complex split re/im, "
                         "Capytaine's e^{-i omega t} convention)"},
             hydra::entry<NetcdfWriter>({.format = "netcdf"}))
