// softpack: hard and soft grains, compressed to jamming and analysed through their cells.
// The commands and their exit codes are in the library (app/main_command.cc), so that a test
// can call exactly what this program does.
#include <softpack/app/commands.h>

#include <string>
#include <vector>

int main(int argc, char **argv)
{
  return softpack::main_command(std::vector<std::string>(argv + 1, argv + argc));
}
