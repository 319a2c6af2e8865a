// Which parameter differences stop a resume (RunCheckpoints, first_parameter_difference): an
// entry added to softpack after a checkpoint was written is taken at its default there, so a run
// that leaves it at the default resumes and one that sets it does not; any other difference, and
// an entry the checkpoint has that this softpack lacks, stop it with the entry's name.
#include <softpack/app/run_checkpoints.h>
#include <softpack/base/parameters.h>

#include <cstdio>
#include <regex>
#include <string>

namespace
{
  int n_failed = 0;

  void expect(const char *what, const std::string &difference, const std::string &wanted)
  {
    const bool ok = difference == wanted;
    n_failed += !ok;
    std::printf("%-62s %s\n  -> \"%s\"\n", what, ok ? "ok" : "FAILED", difference.c_str());
  }

  /** @p text with the line of entry @p name removed, or its value replaced by @p value. */
  std::string edit(const std::string &text, const std::string &name, const std::string &value = "")
  {
    const std::regex line("\n( +)set " + name + " += [^\n]*\n");
    return std::regex_replace(text, line, value.empty() ? std::string("\n") : "\n$1set " + name + " = " + value + "\n");
  }
} // namespace

int main()
{
  using softpack::first_parameter_difference;
  const std::string now = softpack::Parameters::default_text();
  // A checkpoint written before Compression/Loading protocol and Soft bodies/Boundary refinements existed.
  const std::string old = edit(edit(now, "Loading protocol"), "Boundary refinements");
  std::printf("the default text has %s entries the old one lacks\n", old.size() < now.size() ? "two" : "NO");
  expect("the same text", first_parameter_difference(now, now), "");
  expect("entries added since, at their defaults", first_parameter_difference(old, now), "");
  expect("an added entry set to another value",
         first_parameter_difference(old, edit(now, "Boundary refinements", "2")),
         "'Soft bodies/Boundary refinements' is '2' here and (no such entry) in the checkpoint");
  expect("an entry changed", first_parameter_difference(now, edit(now, "Friction coefficient", "0.5")),
         "'Contact/Friction coefficient' is '0.5' here and '0.1' in the checkpoint");
  expect("an entry the checkpoint has and this softpack lacks",
         first_parameter_difference(now, edit(now, "Boundary refinements")),
         "'Soft bodies/Boundary refinements' is (no such entry) here and '0' in the checkpoint");
  std::printf("%s\n", n_failed == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return n_failed ? 1 : 0;
}
