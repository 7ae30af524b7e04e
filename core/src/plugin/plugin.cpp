// Out-of-line virtual destructors: the key functions that put each
// interface's vtable and typeinfo in hydra_core, shared by every plugin.
#include "hydra/plugin/plugin.hpp"
#include "hydra/drift/drift_method.hpp"
#include "hydra/greens/green_function.hpp"
#include "hydra/io/mesh_io.hpp"
#include "hydra/io/result_io.hpp"
#include "hydra/mesh/remesher.hpp"

namespace hydra {

Plugin::~Plugin() = default;
GreenFunction::~GreenFunction() = default;
DriftMethod::~DriftMethod() = default;
MeshReader::~MeshReader() = default;
MeshWriter::~MeshWriter() = default;
MeshGenerator::~MeshGenerator() = default;
MeshRemesher::~MeshRemesher() = default;
ResultWriter::~ResultWriter() = default;
ResultReader::~ResultReader() = default;

}  // namespace hydra
