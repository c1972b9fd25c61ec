// `foon scene RECIPE [-o scene.yaml] [--seed S] [--catalogue FILE] [--data-root DIR] [--coverage]`:
// a table-top scene for a FOON recipe, made from the object catalogue
// (foon/scene/scene_maker.hpp) and written in the scene file format
// (foon/scene/scene_loader.hpp). Without -o, or with -o -, the scene goes to
// stdout; a file is written whole or not at all (a temporary file renamed).
// --coverage prints, instead of the scene, each type of the recipe's start
// nodes with how the catalogue classified it and what the scene made of it.
// A summary (items, types by catalogue match, objects left out) goes to stderr.
// Errors are thrown as foon::Error (a malformed recipe or catalogue is a
// ParseError naming FILE:LINE, bad input; an unwritable output an IoError).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace foon_cli {

class SceneCommand {
 public:
  /// Adds the `scene` subcommand to `app`.
  explicit SceneCommand(CLI::App& app);
  bool parsed() const { return command_->parsed(); }
  /// Runs the parsed command; the exit code.
  int run() const;

 private:
  CLI::App* command_ = nullptr;
  std::string recipe_;
  std::string output_ = "-";
  std::string seed_ = "1";
  std::string catalogue_;
  std::string data_root_;
  bool coverage_ = false;
};

}  // namespace foon_cli
