// Cross-key consistency checks: settings each valid on its own that
// contradict each other. Each throws one InputError line naming the keys.
#include "core/error.hpp"
#include "params/parameters.hpp"
#include "params/value_text.hpp"

namespace sphs {
namespace {

// Exactly one source of initial conditions: a file or a built-in scene.
void check_initial_conditions_source(const Parameters& p) {
  const bool from_file =
      p.has_section("InitialConditions") && !p.get_string("InitialConditions", "file_name").empty();
  const bool from_scene = p.has_section("Scene");
  if (from_file && from_scene)
    throw InputError(p.message("InitialConditions", "file_name",
                               "give either an IC file or Scene:name, not both"));
  if (!from_file && !from_scene)
    throw InputError(p.file().string() +
                     ": no initial conditions: give InitialConditions:file_name or Scene:name");
}

void check_time_line(const Parameters& p) {
  // Comoving runs go from Cosmology:a_begin to a_end (parameter_errors checks those).
  if (!p.has_section("Cosmology") || p.is_set("TimeIntegration", "time_end")) {
    const double begin = p.get_double("TimeIntegration", "time_begin");
    const double end = p.get_double("TimeIntegration", "time_end");
    if (!(end > begin))
      throw InputError(
          p.message("TimeIntegration", "time_end",
                    format_real(end) +
                        " must be later than TimeIntegration:time_begin = " + format_real(begin)));
  }
  const double dt_min = p.get_double("TimeIntegration", "dt_min");
  const double dt_max = p.get_double("TimeIntegration", "dt_max");
  if (dt_min > dt_max)
    throw InputError(p.message(
        "TimeIntegration", "dt_min",
        format_real(dt_min) + " is larger than TimeIntegration:dt_max = " + format_real(dt_max)));
}

void check_sph(const Parameters& p) {
  if (p.get_double("SPH", "neighbours") > 0 && p.get_double("SPH", "resolution_eta") > 0)
    throw InputError(p.message("SPH", "resolution_eta",
                               "give either SPH:neighbours or SPH:resolution_eta, not both"));
  const double h_min = p.get_double("SPH", "h_min"), h_max = p.get_double("SPH", "h_max");
  if (h_max > 0 && h_min > h_max)
    throw InputError(p.message(
        "SPH", "h_min", format_real(h_min) + " is larger than SPH:h_max = " + format_real(h_max)));
  const double a_min = p.get_double("SPH", "alpha_min"), a_max = p.get_double("SPH", "alpha_max");
  if (a_min > a_max)
    throw InputError(
        p.message("SPH", "alpha_min",
                  format_real(a_min) + " is larger than SPH:alpha_max = " + format_real(a_max)));
}

void check_eos(const Parameters& p) {
  if (p.get_string("EoS", "type") == "isothermal" &&
      !(p.get_double("EoS", "isothermal_internal_energy") > 0))
    throw InputError(
        p.message("EoS", "isothermal_internal_energy", "must be > 0 for EoS:type isothermal"));
}

// SWIFT's trigger is a fraction (< 1) or a number of steps (>= 2).
void check_decomposition(const Parameters& p) {
  const double trigger = p.get_double("DomainDecomposition", "trigger");
  if (trigger >= 1 && trigger < 2)
    throw InputError(p.message(
        "DomainDecomposition", "trigger",
        format_real(trigger) + " is neither a fraction (< 1) nor a number of steps (>= 2)"));
}

}  // namespace

std::vector<ParameterCheck> builtin_checks() {
  return {check_initial_conditions_source, check_time_line, check_sph, check_eos,
          check_decomposition};
}

}  // namespace sphs
