// trace-check FILE...: checks yardsim traces against the rules of docs/design.md, section 6; exit 1 on any
// violation. A test aid and an example of reading the trace from outside.
#include <fstream>
#include <iostream>

#include "trace_checker.hpp"

int main(int argc, char** argv) {
  int bad = 0;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i]);
    if (!in) {
      std::cerr << argv[i] << ": cannot open\n";
      bad = 1;
      continue;
    }
    const auto report = yard::test::check_trace(in);
    std::cout << argv[i] << ": " << report.vehicles << " vehicles, " << report.exited << " exited, result "
              << report.result << ", " << report.violation_count << " violations\n";
    for (const auto& v : report.violations) std::cout << "  " << v << "\n";
    if (report.violation_count > 0) bad = 1;
  }
  return bad;
}
