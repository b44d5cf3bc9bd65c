// Placeholder until the command lands.
#include "app/cli/Commands.h"
namespace wsi::cli {
void addRegisterCommand(CLI::App&) {}
}  // namespace wsi::cli
