// wsistack-cli: the headless front end. Each subcommand is a thin shell over core/.
#include <csignal>
#include <iostream>

#include "app/cli/Commands.h"
#include "core/common/Error.h"

namespace wsi::cli {

int& exitCode() {
  static int code = kOk;
  return code;
}

CancelToken& cancelToken() {
  static CancelToken token;
  return token;
}

}  // namespace wsi::cli

namespace {
extern "C" void onSignal(int) { wsi::cli::cancelToken().cancel(); }
}  // namespace

int main(int argc, char** argv) {
  using namespace wsi::cli;
  std::signal(SIGINT, onSignal);  // first: Ctrl+C at any point after start-up cancels cleanly
  std::signal(SIGTERM, onSignal);
  CLI::App app{
      "WSIStack: regional registration of serial whole-slide image stacks.\n"
      "Exit codes: 0 ok, 1 error (message on stderr), 2 bad usage, 3 cancelled,\n"
      "4 finished with failed pairs (register)."};
  app.name("wsistack-cli");
  app.set_version_flag("--version", std::string("wsistack-cli ") + WSI_VERSION);
  app.require_subcommand(1);
  addInfoCommand(app);
  addSynthCommand(app);
  addRegisterCommand(app);
  addEvaluateCommand(app);
  addRoisCommand(app);
  addExportCommand(app);
  addLumenCommand(app);
  addMeshCommand(app);
  addAnalyseCommand(app);
  addSuggestCommand(app);
  addMapCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  } catch (const wsi::UsageError& e) {
    std::cerr << "wsistack-cli: " << e.what() << "\n";
    return kUsage;
  } catch (const wsi::Cancelled&) {
    std::cerr << "wsistack-cli: cancelled, nothing partial was written\n";
    return kCancelled;
  } catch (const std::exception& e) {
    std::cerr << "wsistack-cli: " << e.what() << "\n";
    return kError;
  }
  return exitCode();
}
