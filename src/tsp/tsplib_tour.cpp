// TSPLIB documents hnav writes (instances for external solvers, tours) and the `.tour` reader.

#include <cmath>
#include <cstdio>
#include <sstream>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/tsp/tsplib.hpp"
#include "tsp/tsplib_text.hpp"

namespace hnav::tsp {

using detail::parseNumber;
using detail::tokens;
using detail::trim;
using detail::upper;

std::string formatTsplib(const TspProblem& problem) {
  const int n = problem.size();
  std::string name = problem.name();
  for (char& c : name)
    if (c == '\n' || c == '\r') c = ' ';
  std::string out;
  out += "NAME: " + name + "\nTYPE: " + (problem.symmetric() ? "TSP" : "ATSP") +
         "\nDIMENSION: " + std::to_string(n) + "\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: " +
         (problem.symmetric() ? "UPPER_ROW" : "FULL_MATRIX") + "\nEDGE_WEIGHT_SECTION\n";
  char buf[32];
  for (int i = 0; i < n; ++i) {
    bool any = false;
    for (int j = problem.symmetric() ? i + 1 : 0; j < n; ++j) {
      std::snprintf(buf, sizeof buf, any ? " %.17g" : "%.17g", problem.cost(i, j));
      out += buf;
      any = true;
    }
    if (any) out += "\n";
  }
  out += "EOF\n";
  return out;
}

std::string formatTour(const std::string& name, const std::vector<int>& route, double length) {
  std::ostringstream out;
  out.precision(17);
  out << "NAME : " << name << ".tour\n"
      << "COMMENT : Length " << length << " (hnav)\n"
      << "TYPE : TOUR\n"
      << "DIMENSION : " << route.size() << "\n"
      << "TOUR_SECTION\n";
  for (int c : route) out << c + 1 << "\n";
  out << "-1\nEOF\n";
  return out.str();
}

void writeTour(const std::filesystem::path& path, const std::string& name, const std::vector<int>& route,
               double length) {
  writeFileAtomic(path, formatTour(name, route, length));
}

std::vector<int> readTour(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  const std::string source = path.string();
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool in_section = false;
  int dimension = 0;  // from the DIMENSION header; 0 = not given
  std::vector<int> route;
  auto finish = [&](int at_line) {
    if (dimension > 0 && static_cast<int>(route.size()) != dimension) {
      throw InputError(source, "the tour lists " + std::to_string(route.size()) + " nodes, DIMENSION says " +
                                   std::to_string(dimension), at_line);
    }
    return route;
  };
  while (std::getline(in, line)) {
    ++line_no;
    const auto tok = tokens(line);
    if (tok.empty()) continue;
    if (!in_section) {
      const std::string key = upper(tok[0]);
      if (key.rfind("TOUR_SECTION", 0) == 0) {
        in_section = true;
      } else if (key.rfind("DIMENSION", 0) == 0) {
        const std::size_t colon = line.find(':');
        const auto v = parseNumber(colon == std::string::npos ? (tok.size() > 1 ? tok[1] : std::string_view())
                                                              : trim(std::string_view(line).substr(colon + 1)));
        if (!v || *v != std::floor(*v) || *v < 1 || *v > kMaxCities) {
          throw InputError(source, "DIMENSION must be an integer in 1.." + std::to_string(kMaxCities), line_no);
        }
        dimension = static_cast<int>(*v);
      }
      continue;
    }
    const int max_node = dimension > 0 ? dimension : kMaxCities;
    for (const auto t : tok) {
      if (upper(t) == "EOF") return finish(line_no);
      const auto v = parseNumber(t);
      if (!v || *v != std::floor(*v)) {
        throw InputError(source, "tour entry '" + std::string(t) + "' is not an integer", line_no);
      }
      if (*v == -1) return finish(line_no);
      if (*v < 1 || *v > max_node) {
        throw InputError(source, "tour entry " + std::string(t) + " is not a node 1.." + std::to_string(max_node),
                         line_no);
      }
      if (static_cast<int>(route.size()) == max_node) {
        throw InputError(source, "the tour lists more than " + std::to_string(max_node) + " nodes", line_no);
      }
      route.push_back(static_cast<int>(*v) - 1);
    }
  }
  if (!in_section) throw InputError(source, "no TOUR_SECTION");
  return finish(line_no);
}

}  // namespace hnav::tsp
