#include "GranOO/DEM/StateRecord.hpp"

#include "GranOO/Util/Error.hpp"

namespace DEM {

namespace {

constexpr const char* Hint =
    "the checkpoint was written by another GranOO build or for another input: restart with "
    "the input and the build that wrote it, or start the run again";

template <class Map>
const typename Map::mapped_type& Find(const Map& map, const std::string& name, const char* what) {
  const auto found = map.find(name);
  if (found == map.end())
    throw Util::Error("the saved state has no " + std::string(what) + " '" + name + "'", {}, Hint);
  return found->second;
}

template <class T>
const T& Single(const std::vector<T>& values, const std::string& name) {
  if (values.size() != 1)
    throw Util::Error("the saved state's '" + name + "' holds " + std::to_string(values.size()) +
                          " values, not one",
                      {}, Hint);
  return values.front();
}

} // namespace

void StateRecord::Put(const std::string& name, std::vector<double> values) {
  doubles[name] = std::move(values);
}

void StateRecord::Put(const std::string& name, std::vector<std::int64_t> values) {
  integers[name] = std::move(values);
}

void StateRecord::PutText(const std::string& name, std::string text) {
  texts[name] = std::move(text);
}

const std::vector<double>& StateRecord::Doubles(const std::string& name) const {
  return Find(doubles, name, "numbers");
}

const std::vector<std::int64_t>& StateRecord::Integers(const std::string& name) const {
  return Find(integers, name, "integers");
}

double StateRecord::Double(const std::string& name) const { return Single(Doubles(name), name); }

std::int64_t StateRecord::Integer(const std::string& name) const {
  return Single(Integers(name), name);
}

const std::string& StateRecord::Text(const std::string& name) const {
  return Find(texts, name, "text");
}

} // namespace DEM
