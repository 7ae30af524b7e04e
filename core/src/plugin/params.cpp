#include "hydra/plugin/params.hpp"

#include "hydra/error.hpp"

namespace hydra {

void ParamSet::set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }

bool ParamSet::has(const std::string& name) const { return values_.count(name) > 0; }

const ParamValue& ParamSet::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw Error("internal: parameter '" + name + "' was not set");
  return it->second;
}

template <class T>
static const T& typed(const ParamValue& v, const std::string& name, const char* type) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw Error("internal: parameter '" + name + "' is not of type " + type);
}

double ParamSet::real(const std::string& name) const {
  const ParamValue& v = get(name);
  // An integer literal is a valid real.
  if (const long long* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  return typed<double>(v, name, "real");
}
long long ParamSet::integer(const std::string& name) const { return typed<long long>(get(name), name, "integer"); }
bool ParamSet::boolean(const std::string& name) const { return typed<bool>(get(name), name, "boolean"); }
const std::string& ParamSet::string(const std::string& name) const {
  return typed<std::string>(get(name), name, "string");
}
const std::vector<double>& ParamSet::real_list(const std::string& name) const {
  return typed<std::vector<double>>(get(name), name, "list of reals");
}

ParamSet ParamSet::defaults(const std::vector<ParamSpec>& specs) {
  ParamSet set;
  for (const auto& s : specs)
    if (s.default_value) set.set(s.name, *s.default_value);
  return set;
}

}  // namespace hydra
