#pragma once
// What a run produces, handed to result writers (I/O plugins).
//
// Every quantity is also offered as a tidy table (one observation per row,
// SI units), so a writer for a new format never needs to know each quantity.

#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "hydra/environment.hpp"
#include "hydra/hydrostatics/hydrostatics.hpp"

namespace hydra {

struct BodyResults {
  std::string name;
  bool fixed = false;
  Hydrostatics hydrostatics;
};

// First-order results at one frequency for one Green function. Matrices are
// 6B x 6B (added mass, damping) or 6B x headings (forces per unit wave
// amplitude, motions per unit amplitude, rotations in rad/m), about each
// body's reference point, time dependence e^{i omega t}.
struct FrequencyResults {
  std::string green;
  double omega = 0.0;  // rad/s; 0 and infinity are the limiting frequencies
  Eigen::MatrixXd added_mass, damping;
  Eigen::MatrixXcd froude_krylov, diffraction, excitation, rao;  // no columns at limiting frequencies
  // Kochin function of the total disturbance (diffraction + radiation by the
  // motions), directions x headings, when outputs.kochin_directions > 0
  // (normalisation: FirstOrderSolution::kochin).
  Eigen::MatrixXcd kochin;
};

// One mean drift value of one method (per unit wave amplitude squared).
struct DriftResult {
  std::string green, method;
  double omega = 0.0;
  double heading_deg = 0.0;
  int body = 0, dof = 0;
  std::string term;  // "total" or a breakdown term
  double value = 0.0;
};

// ---- Panel fields (for writers with PluginDescriptor::needs_panel_fields) ----
// Kept apart from the rest: they grow as panels x problems x frequencies and
// are filled only when a writer asks for them.

// One body's hull panels as solved: the full mesh after symmetry reflection,
// without the irregular-frequency lid; vertices, centroids, normals (into the
// fluid) and areas as the solver used them.
struct BodyPanels {
  std::string body;
  std::vector<Panel> panels;
};

// Complex pressure amplitudes at the panel centroids of every body (rows: the
// panels of PanelFields::bodies one body after another), time dependence
// e^{i omega t}, phase reference the incident elevation at x = y = 0.
struct PanelPressures {
  std::string green;
  double omega = 0.0;  // rad/s, a regular frequency (none at omega = 0 or infinity)
  // panels x 6B: radiation pressure per unit motion amplitude (m, or rad) of
  // body dof j, p = -rho dPhi/dt = rho omega^2 phi_j with phi_j the potential
  // per unit velocity (as WAMIT's .5p), so that -∫ p n_i dS = omega^2 A_ij - i omega B_ij.
  Eigen::MatrixXcd radiation;
  // panels x headings: total pressure of the incident and diffracted waves
  // per unit wave amplitude (body held fixed), -∫ p n_i dS = the excitation force.
  Eigen::MatrixXcd diffraction;
};

struct PanelFields {
  std::vector<BodyPanels> bodies;
  std::vector<PanelPressures> frequencies;  // in RunResults::frequencies order, limiting frequencies left out
  // The first row of body b's panels in the pressure matrices.
  Eigen::Index first_row(std::size_t body) const {
    Eigen::Index row = 0;
    for (std::size_t b = 0; b < body; ++b) row += static_cast<Eigen::Index>(bodies[b].panels.size());
    return row;
  }
};

// How a run was made, for reports (the html writer) and provenance: filled by
// run_pipeline (and the app: the config as given). Writers of data tables may
// ignore it. Times in seconds of wall time.
struct RunMetadata {
  std::string config_file;             // as given on the command line
  std::string config_text;             // the YAML as read, before overrides
  std::vector<std::string> overrides;  // hydra run --set KEY=VALUE, in order
  std::string hydra_version;
  std::string started;  // local time, ISO 8601 ("2025-01-31T14:05:00+0100")
  std::string host;
  int threads = 0;  // the run's threads (parallel.threads, else OpenMP's default)
  struct PluginUse {
    std::string role;  // "mesh", "green", "drift", "output"
    std::string name, kind, version;
  };
  std::vector<PluginUse> plugins;  // each plugin once per role
  struct BodyPanels {
    std::string body;
    int hull = 0, lid = 0;  // panels of the full (reflected) body
  };
  std::vector<BodyPanels> panels;
  struct FrequencyTiming {
    std::string green;
    double omega = 0.0;
    double assembly = 0.0, factorization = 0.0, solve = 0.0;  // SolveTimings
  };
  std::vector<FrequencyTiming> timings;                          // in the order of RunResults::frequencies
  std::vector<std::pair<std::string, double>> rankine_assembly;  // per Green function: frequency-independent part
  double wall_seconds = 0.0;                                     // from the start to the results, before the writers
  // What an incomplete run misses (its tables leave these frequencies out):
  // the frequencies that failed at run time, and the signal (SIGINT,
  // SIGTERM) that stopped the run before every frequency was solved, 0 if none.
  struct FrequencyFailure {
    std::string green;
    double omega = 0.0;
    std::string message;
  };
  std::vector<FrequencyFailure> failures;
  int interrupted_by = 0;
};

// What the app's last line and report.html say of an incomplete run: the
// signal that stopped it ("SIGINT"; "signal N" for one without a name), and
// the command that continues it, "`hydra run CONFIG --set K=V ... --resume`"
// with the config file and overrides of the metadata (CONFIG if it has none).
std::string signal_name(int signal);
std::string resume_command(const RunMetadata& metadata);

struct RunResults {
  std::string name;
  Environment environment;
  // WAMIT's ULEN, the length non-dimensional output is scaled by (the first
  // body's Mesh::length_scale(), from its GDF file); not a geometric scale.
  double length_scale = 1.0;
  std::vector<BodyResults> bodies;
  std::vector<double> headings_deg;
  std::vector<FrequencyResults> frequencies;
  std::vector<DriftResult> drift;
  PanelFields panel_fields;  // empty unless a writer needs it (above)
  RunMetadata metadata;
};

// For each Green function, body, dof and pair of drift methods, the largest
// difference over frequency and heading: absolute, and relative to the
// largest magnitude either method reaches for that dof (0 where that dof is
// round-off, below 1e-6 of the body's largest force or moment: zero by symmetry).
struct DriftComparison {
  std::string green;
  int body = 0, dof = 0;
  std::string method_a, method_b;
  double max_absolute = 0.0, max_relative = 0.0;
};
std::vector<DriftComparison> compare_drift(const RunResults& results);

// For each pair of Green functions run on the same frequencies, quantity
// (added_mass, damping: diagonal terms; excitation, rao: every heading) and
// body dof, the largest difference over frequency (and heading): absolute,
// and relative to the largest magnitude either reaches for that dof (0 where
// both are round-off, below 1e-9 of the quantity's largest value).
struct GreenComparison {
  std::string quantity;
  int body = 0, dof = 0;
  std::string green_a, green_b;
  double max_absolute = 0.0, max_relative = 0.0;
};
std::vector<GreenComparison> compare_greens(const RunResults& results);

using Cell = std::variant<std::string, double, long long>;

struct Table {
  std::string name;                  // file stem: "hydrostatics"
  std::vector<std::string> columns;  // header row
  std::vector<std::vector<Cell>> rows;
};

// The tidy tables of a run (docs/config.md, "Files written"): hydrostatics,
// and with frequencies added_mass, damping, excitation, rao (and kochin if
// asked for), and with drift methods drift, drift_terms, drift_comparison;
// with two Green functions or more, green_comparison.
std::vector<Table> tidy_tables(const RunResults& results);

// The table as CSV: the header row, then a line per row; reals in the
// shortest form that reads back to the same double, text quoted as RFC 4180
// asks where it holds a comma, quote or line end.
std::string csv_text(const Table& table);

}  // namespace hydra
