// The fixture of tests/docs/mutate_test.py: scripts/mutate --list must find the mutants each line's
// "expect:" comment names, and none on the lines marked "expect: none". Not compiled.
#include <string>
#include <vector>

namespace fixture {

double clamp_share(double share, double limit) {
  if (share > limit) return limit;  // expect: relational negate
  return share * 0.8;               // expect: constant return
}

int count_below(const std::vector<int>& values, int bound) {
  int n = 0;
  for (std::size_t i = 0; i < values.size(); ++i)  // expect: relational bound
    if (values[i] <= bound) ++n;                   // expect: relational negate
  return n;                                        // expect: return
}

std::string label(int speeds, int matching) {
  std::string text = "a < b";  // expect: none
  // if (speeds == matching) return text;  expect: none
  text += std::to_string(ratio(matching, speeds));  // expect: drop swap
  return text;                                      // expect: return
}

}  // namespace fixture
