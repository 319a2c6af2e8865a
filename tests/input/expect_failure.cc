// Runs `softpack run FILE.prm` (or the arguments on a first line "# softpack-args: ...") in a
// directory that already holds existing_output/keep.txt, and reports what a user would see:
// the message, whether the exit status was non-zero, and whether existing_output was left as it was.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

int main(int argc, char **argv)
{
  if (argc != 2)
    return 2;
  const std::string prm = argv[1];
  fs::remove_all("existing_output");
  fs::create_directories("existing_output");
  std::ofstream("existing_output/keep.txt") << "results of an earlier run\n";

  std::string   args = "run " + prm, first_line;
  std::ifstream in(prm);
  std::getline(in, first_line);
  const std::string tag = "# softpack-args:";
  if (first_line.rfind(tag, 0) == 0)
    args = first_line.substr(tag.size());

  FILE *pipe = popen((std::string(SOFTPACK_BINARY) + " " + args + " 2>&1").c_str(), "r");
  std::array<char, 4096> buffer{};
  std::string            text;
  while (fgets(buffer.data(), buffer.size(), pipe))
    text += buffer.data();
  const int status = pclose(pipe);
  const int code   = WIFEXITED(status) ? WEXITSTATUS(status) : -1;

  std::cout << text;
  std::cout << "exit status: " << (code != 0 ? "non-zero" : "ZERO") << " (" << code << ")\n";
  unsigned int n_files = 0;
  for (const auto &e : fs::directory_iterator("existing_output"))
    n_files += e.path().filename() != "keep.txt";
  std::cout << "existing_output/keep.txt: " << (fs::exists("existing_output/keep.txt") ? "kept" : "LOST")
            << ", new files there: " << n_files << "\n";
  return 0;
}
