// The commands that open fovx to other implementations and to reviewers: fovx eval and fovx conform
// (the conformance protocol, spec/conformance.md) and fovx trace (docs/auditing.md).

#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>

#include "fovx/cli/command_line.hpp"
#include "fovx/cli/data_directory.hpp"
#include "fovx/cli/trace_command.hpp"
#include "fovx/conformance/registry.hpp"
#include "fovx/conformance/vector_runner.hpp"
#include "fovx/core/invalid_argument.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;

// One evaluation; returns the message of a failure, or an empty string.
std::string evaluate_to(const std::string& id, const std::string& text, std::ostream& out) {
  const nlohmann::json inputs = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (inputs.is_discarded()) return "not one valid JSON object";
  try {
    out << conformance::evaluate(id, inputs).dump() << "\n";
    return "";
  } catch (const conformance::ProtocolError& e) {
    return e.what();
  } catch (const InvalidArgument& e) {
    return std::string("rejected: ") + e.what();
  }
}

// What fovx eval was asked: one ID, or the list; with jsonl one object a line, and with keep_going a
// failing line does not end the batch (the sweeps of tools/sweeps/ evaluate thousands of cases in one run).
struct EvalRequest {
  std::string id;
  bool list = false;
  bool jsonl = false;
  bool keep_going = false;
};

// Evaluates stdin line by line (--jsonl).
int run_eval_lines(const EvalRequest& request, std::ostream& out, std::ostream& err) {
  std::string line;
  bool failed = false;
  for (int number = 1; std::getline(std::cin, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string failure = evaluate_to(request.id, line, out);
    if (!failure.empty()) {
      err << "fovx eval " << request.id << ": stdin line " << number << ": " << failure << "\n";
      if (!request.keep_going) return 2;
      failed = true;
    }
  }
  return failed ? 2 : 0;
}

int run_eval(const EvalRequest& request, std::ostream& out, std::ostream& err) {
  const std::string& id = request.id;
  if (request.list) {
    for (const auto& e : conformance::all_evaluators()) out << e.id << "\n";
    return 0;
  }
  if (id.empty()) {
    err << "fovx eval: give a spec ID (or --list)\n";
    return 2;
  }
  try {
    conformance::evaluator_of(id);  // an unknown ID is said before stdin is waited for
  } catch (const conformance::ProtocolError& e) {
    err << "fovx eval " << id << ": " << e.what() << "\n";
    return 2;
  }
  if (request.jsonl) return run_eval_lines(request, out, err);
  const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
  const std::string failure = evaluate_to(id, text, out);
  if (failure.empty()) return 0;
  err << "fovx eval " << id << ": stdin: " << failure << "\n";
  return 2;
}

struct ConformRequest {
  std::vector<std::string> files;
  std::string only_id;
};

struct TraceArguments {
  TraceRequest request;
  std::string root = default_trace_root().string();
  std::string html;
  std::string seed;
};

}  // namespace

CommandLine eval_command_line(CLI::App& app) {
  auto request = std::make_shared<EvalRequest>();
  auto* eval = app.add_subcommand("eval", "Evaluate one spec entry: JSON inputs on stdin, JSON outputs on stdout");
  eval->add_option("id", request->id, "Spec ID, e.g. EQ-2.4");
  eval->add_flag("--list", request->list, "List the spec IDs that can be evaluated");
  auto* jsonl = eval->add_flag("--jsonl", request->jsonl, "Batch: one JSON object of inputs per stdin line, one output line each");
  eval->add_flag("--keep-going", request->keep_going,
                 "With --jsonl: a failing line is reported and the batch goes on (exit status 2 at the end)")
      ->needs(jsonl);
  return {eval, [request](std::ostream& out, std::ostream& err) { return run_eval(*request, out, err); }};
}

CommandLine conform_command_line(CLI::App& app) {
  auto request = std::make_shared<ConformRequest>();
  auto* conform = app.add_subcommand("conform", "Run conformance vector files (.jsonl) or directories of them");
  conform->add_option("files", request->files, "Vector files or directories")->required();
  conform->add_option("--id", request->only_id, "Run only the vectors of this spec ID");
  return {conform, [request](std::ostream& out, std::ostream&) {
            const std::vector<fs::path> paths(request->files.begin(), request->files.end());
            return conformance::run_vector_files(paths, out, request->only_id).failed == 0 ? 0 : 1;
          }};
}

CommandLine trace_command_line(CLI::App& app) {
  auto arguments = std::make_shared<TraceArguments>();
  auto* trace = app.add_subcommand("trace", "Print the spec coverage table; fails when traceability is broken");
  trace
      ->add_option("--root", arguments->root, "Project root holding spec/, src/, tests/, fixtures/ (default: the checkout of a build tree)")
      ->capture_default_str();
  trace->add_option("query", arguments->request.query,
                    "An EQ- or ALG- ID, or an equation number as printed ((2.20), \\tag{4.13}, eq. 4.13): its dissertation "
                    "lines, spec entry, errata, functions, tests and vectors on one screen");
  trace->add_option("--html", arguments->html, "Write the whole trace as a static site into this directory (index.html)");
  trace->add_option("--seed", arguments->seed,
                    "The dissertation's text (default: ROOT/../shared/seed/000_512325ba376726f9.txt when it exists)");
  return {trace, [arguments](std::ostream& out, std::ostream& err) {
            if (arguments->root.empty()) {
              err << "fovx trace: give --root DIR, a checkout holding spec/, src/ and tests/ (an installed fovx has no sources to trace)\n";
              return 2;
            }
            TraceRequest request = arguments->request;
            request.root = arguments->root;
            request.html_dir = arguments->html;
            request.seed = arguments->seed;
            return run_trace(request, out, err);
          }};
}

}  // namespace fovx::cli
