#pragma once
// HydRA version and plugin ABI version.
//
// kAbiVersion changes whenever a public interface a plugin compiles against
// (plugin/, greens/, drift/, io/, mesh/, results.hpp) changes layout or
// virtual-function order. A plugin built against another ABI version is
// refused at load time with an error naming its library file.

namespace hydra {

inline constexpr const char* kVersion = "0.1.0";
inline constexpr int kAbiVersion = 7;  // 2: GreenFunction::supports_frequency; 3: influence_wave_pair;
                                       // 4: IoPlugin::read_results, RunResults::length_scale,
                                       //    PluginDescriptor::readable_result_formats/reader_params;
                                       // 5: DriftInput::external
                                       // 6: RunResults::panel_fields, PluginDescriptor::needs_panel_fields,
                                       //    RunResults::metadata (RunMetadata)
                                       // 7: RunMetadata::failures, interrupted_by; FirstOrderSolution's
                                       //    PanelOrbits (panel_flow by symmetry)

}  // namespace hydra
