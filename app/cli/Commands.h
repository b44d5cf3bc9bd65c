#pragma once
// Each subcommand lives in its own file and registers itself on the CLI11 app.
// Exit codes (documented in docs/cli.md and --help): 0 ok, 1 runtime/IO error, 2 usage error,
// 3 cancelled (SIGINT), 4 finished but some pairs failed (register only).
#include <string>

#include <CLI/CLI.hpp>

#include "core/common/EnumNames.h"

namespace wsi::cli {

enum ExitCode { kOk = 0, kError = 1, kUsage = 2, kCancelled = 3, kPartial = 4 };

void addInfoCommand(CLI::App& app);
void addSynthCommand(CLI::App& app);
void addRegisterCommand(CLI::App& app);
void addEvaluateCommand(CLI::App& app);
void addRoisCommand(CLI::App& app);
void addExportCommand(CLI::App& app);
void addLumenCommand(CLI::App& app);
void addMeshCommand(CLI::App& app);
void addAnalyseCommand(CLI::App& app);
void addSuggestCommand(CLI::App& app);
void addMapCommand(CLI::App& app);

// An option for a named enum (core/common/EnumNames.h): its names on the command line, anything else
// refused by CLI11 with the list of names. `value` must outlive the parse.
template <NamedEnum E>
CLI::Option* addEnumOption(CLI::App* cmd, const std::string& name, E& value, const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          name, [&value, name](const std::string& s) { value = enumFromName<E>(s, name); }, help)
      ->check(CLI::IsMember(namesOf<E>()))
      ->default_str(toString(value));
}

}  // namespace wsi::cli

#include "core/field/MergedField.h"

namespace wsi::cli {

// The merged field's options (--field-reach, --field-step), shared by export and map.
void addFieldOptions(CLI::App* cmd, FieldParams& p);

// Set by the subcommand callbacks; main returns it.
int& exitCode();

}  // namespace wsi::cli

#include "core/common/Progress.h"

namespace wsi::cli {
// Cancelled by SIGINT/SIGTERM; pass Progress(&sink, &cancelToken()) to core.
CancelToken& cancelToken();
}  // namespace wsi::cli
