// chaoreo-cli graph MODEL --joint NAME [--format dot|json] [--no-self-loops]: one joint's
// transition graph (the seed's figure 3), for Graphviz or scripts.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/cli/commands.h"
#include "core/grammar/model_file.h"

namespace chaoreo::cli {

namespace {

struct GraphArgs {
  std::string model;
  std::string joint;
  std::string format = "dot";
  bool noSelfLoops = false;
};

std::string dotEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

void run(const GraphArgs& args) {
  const GrammarModel model = loadGrammarModel(args.model);
  const std::optional<int> joint = model.skeleton().findJoint(args.joint);
  if (!joint) throw std::invalid_argument(fmt::format("the model has no joint '{}'", args.joint));
  if (!model.isModelled(*joint)) {
    throw std::invalid_argument(fmt::format("joint '{}' is masked out of the model", args.joint));
  }
  const TransitionGraph& graph = model.graph(*joint);
  const Vocabulary& vocabulary = model.vocabulary(*joint);
  std::vector<bool> connected(graph.stateCount(), false);
  std::vector<const Transition*> shown;
  for (const Transition& t : graph.edges()) {
    if (args.noSelfLoops && t.from == t.to) continue;
    shown.push_back(&t);
    connected[t.from] = connected[t.to] = true;
  }
  if (args.format == "json") {
    nlohmann::json states = nlohmann::json::array();
    for (int s = 0; s < vocabulary.size(); ++s) {
      const Eigen::Quaterniond& q = vocabulary.state(s);
      nlohmann::json state = {
          {"id", s}, {"q", {q.w(), q.x(), q.y(), q.z()}}, {"out_count", graph.outCount(s)}};
      if (!vocabulary.label(s).empty()) state["label"] = vocabulary.label(s);
      states.push_back(state);
    }
    nlohmann::json edges = nlohmann::json::array();
    for (const Transition* t : shown) {
      edges.push_back(
          {{"from", t->from}, {"to", t->to}, {"count", t->count}, {"weight", t->weight}});
    }
    std::cout << nlohmann::json{{"joint", args.joint},
                                {"self_loops", selfLoopPolicyName(graph.policy().selfLoops)},
                                {"states", states},
                                {"edges", edges}}
                     .dump(2)
              << "\n";
    return;
  }
  // DOT: isolated vertices are left out, as in the seed's figure.
  fmt::print("digraph \"{}\" {{\n  node [shape=circle];\n", dotEscape(args.joint));
  for (int s = 0; s < graph.stateCount(); ++s) {
    if (!connected[s]) continue;
    const std::string& label = vocabulary.label(s);
    fmt::print("  s{} [label=\"{}\"];\n", s, label.empty() ? std::to_string(s) : dotEscape(label));
  }
  for (const Transition* t : shown) {
    fmt::print("  s{} -> s{} [label=\"{:.2f}\", weight={}];\n", t->from, t->to, t->weight,
               t->count);
  }
  fmt::print("}}\n");
}

}  // namespace

void addGraphCommand(CLI::App& app) {
  auto args = std::make_shared<GraphArgs>();
  CLI::App* cmd = app.add_subcommand("graph", "Export one joint's transition graph (dot or json)");
  cmd->add_option("model", args->model, "Model file written by train")->required();
  cmd->add_option("--joint", args->joint, "Joint name")->required();
  cmd->add_option("--format", args->format, "dot|json")
      ->check(CLI::IsMember({"dot", "json"}))
      ->capture_default_str();
  cmd->add_flag("--no-self-loops", args->noSelfLoops, "Leave self-loops out");
  cmd->callback([args] { run(*args); });
}

}  // namespace chaoreo::cli
