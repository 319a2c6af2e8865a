#pragma once
// Tests that run the softpack executable (SOFTPACK_BINARY, set by the test's CMakeLists) and read
// what it wrote: its exit status and screen output, a number from a summary.json, a CSV by column.

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace softpack_tests
{
  /** `softpack ARGS`: its exit status, its stdout and stderr in @p text. */
  inline int run_softpack(const std::string &args, std::string &text)
  {
    FILE *pipe = popen((std::string(SOFTPACK_BINARY) + " " + args + " 2>&1").c_str(), "r");
    std::array<char, 4096> buffer{};
    text.clear();
    while (fgets(buffer.data(), buffer.size(), pipe))
      text += buffer.data();
    const int status = pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  /** The number under "KEY" in a JSON file (true 1, false 0, null NaN; -999 if absent). */
  inline double json_value(const std::string &file, const std::string &key)
  {
    std::ifstream     in(file);
    std::stringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    std::smatch       m;
    if (!std::regex_search(text, m, std::regex("\"" + key + "\": ([-+0-9.eE]+|true|false|null)")))
      return -999;
    return m[1] == "true" ? 1 : m[1] == "false" ? 0 : m[1] == "null" ? NAN : std::stod(m[1]);
  }

  /** A CSV file as columns, its first line's names in @p header. */
  inline std::vector<std::vector<double>> read_csv(const std::string &file, std::vector<std::string> &header)
  {
    std::ifstream in(file);
    std::string   line, cell;
    std::getline(in, line);
    header.clear();
    for (std::stringstream s(line); std::getline(s, cell, ',');)
      header.push_back(cell);
    std::vector<std::vector<double>> columns(header.size());
    while (std::getline(in, line))
      {
        std::stringstream s(line);
        for (std::size_t k = 0; k < header.size() && std::getline(s, cell, ','); ++k)
          columns[k].push_back(std::stod(cell));
      }
    return columns;
  }
} // namespace softpack_tests
