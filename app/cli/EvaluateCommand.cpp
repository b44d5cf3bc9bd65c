// Placeholder until the command lands.
#include "app/cli/Commands.h"
namespace wsi::cli {
void addEvaluateCommand(CLI::App&) {}
}  // namespace wsi::cli
