#include "fluid/cell_field.hpp"

namespace urosim::fluid {

void pack(const CellField& f, const Box& b, std::vector<double>& buf) {
  buf.clear();
  pack_append(f, b, buf);
}

void pack_append(const CellField& f, const Box& b, std::vector<double>& buf) {
  for_each_cell(b, [&](int i, int j, int k) { buf.push_back(f(i, j, k)); });
}

std::size_t unpack(CellField& f, const Box& b, const std::vector<double>& buf, std::size_t at) {
  for_each_cell(b, [&](int i, int j, int k) { f(i, j, k) = buf[at++]; });
  return at;
}

}  // namespace urosim::fluid
