#pragma once
// HydRA version and plugin ABI version.
//
// kAbiVersion changes whenever a file of the SDK (core/include/hydra/, this
// file aside) changes: scripts/check-abi, run by scripts/test, fails when one
// did and kAbiVersion did not (core/abi.txt records each version's digest).
// A plugin built against another ABI version, or with another compiler,
// standard library, Eigen or NDEBUG (plugin/build_fingerprint.hpp), is
// refused at load time with an error naming its library file.

namespace hydra {

inline constexpr const char* kVersion = "0.1.0";
inline constexpr int kAbiVersion = 13;  // 2: GreenFunction::supports_frequency; 3: influence_wave_pair;
                                        // 4: IoPlugin::read_results, RunResults::length_scale,
                                        //    PluginDescriptor::readable_result_formats/reader_params;
                                        // 5: DriftInput::external
                                        // 6: RunResults::panel_fields, PluginDescriptor::needs_panel_fields,
                                        //    RunResults::metadata (RunMetadata)
                                        // 7: RunMetadata::failures, interrupted_by; FirstOrderSolution's
                                        //    PanelOrbits (panel_flow by symmetry)
                                        // 8: the SDK is core/include/hydra alone (solver, registry, config,
                                        //    pipeline moved to core/src); FirstOrderSolution without solver
                                        //    bookkeeping; Environment in environment.hpp; hydra_plugin_build
                                        // 9: GreenFunction::validate (every refusal for an environment,
                                        //    panels and frequencies) replaces supports() and
                                        //    supports_frequency(); prepare() no longer refuses
                                        //    and io/line_reader.hpp (the mesh readers' line-reader toolkit)
                                        // 10: role-sized interfaces (io/mesh_io.hpp: MeshReader, MeshWriter,
                                        //     MeshGenerator; io/result_io.hpp: ResultWriter, ResultReader)
                                        //     replace IoPlugin; a library holds entries registered by class
                                        //     (hydra::entry<T>, HYDRA_PLUGIN(info, entries...): the entry point
                                        //     hydra_plugin_entries replaces hydra_plugin_descriptor/create);
                                        //     PluginDescriptor: role and role data (RoleSpec) instead of the
                                        //     I/O fields
                                        // 11: stateless GreenFunction (validate, bind) and the immutable
                                        //     GreenKernel filling core-allocated blocks (BlockRequest,
                                        //     WaveFrequency, KernelProperties); no prepare(), influence_*()
                                        // 12: MeshRemesher (mesh/remesher.hpp: a remesher plugin of the
                                        //     wetted surface), PluginRole::mesh_remesher, RemesherSpec
                                        // 13: FirstOrderSolution::kochin(weights, thetas, KochinForm),
                                        //     the Kochin function of the sources (KochinForm::sources)

}  // namespace hydra
