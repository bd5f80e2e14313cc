// intentctl: a small command line over intentd's API.
//   intentctl [--url URL] agents|agent ID|goals|cameras|watch [--json] [--duration S]
// Exit status: 0 done, 1 the server refused or could not be reached, 2 bad arguments.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "intent/cli/cli.h"
#include "intent/client/http_client.h"

namespace {

using nlohmann::json;

std::string fixed(double v, int decimals = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A failed request: print the server's {"error", "path"} and return 1.
int refused(const intent::client::HttpResponse& r) {
  const json body = json::parse(r.body, nullptr, false);
  std::cerr << "intentctl: server answered " << r.status;
  if (body.is_object() && body.contains("error")) std::cerr << ": " << body["error"].get<std::string>();
  std::cerr << "\n";
  return 1;
}

double probabilityOf(const json& agent, int goal) {
  for (const auto& g : agent["goals"])
    if (g["id"] == goal) return g["p"].get<double>();
  return 0.0;
}

void printAgents(const json& body) {
  std::printf("%-12s %-6s %8s %8s %7s %7s %5s %6s\n", "id", "kind", "x_m", "y_m", "vx_mps", "vy_mps", "goal", "p");
  for (const auto& a : body["agents"]) {
    const int goal = a["most_likely_goal"].get<int>();
    std::printf("%-12s %-6s %8.2f %8.2f %7.2f %7.2f %5d %6.3f\n", a["id"].get<std::string>().c_str(),
                a["kind"].get<std::string>().c_str(), a["position"][0].get<double>(), a["position"][1].get<double>(),
                a["velocity"][0].get<double>(), a["velocity"][1].get<double>(), goal, probabilityOf(a, goal));
  }
  std::printf("%zu agents at t=%s s\n", body["agents"].size(), fixed(body["stamp"].get<double>(), 1).c_str());
}

void printAgent(const json& a) {
  std::printf("%s (%s) at (%.2f, %.2f) m moving (%.2f, %.2f) m/s, most likely goal %d, %.1f s away\n",
              a["id"].get<std::string>().c_str(), a["kind"].get<std::string>().c_str(), a["position"][0].get<double>(),
              a["position"][1].get<double>(), a["velocity"][0].get<double>(), a["velocity"][1].get<double>(),
              a["most_likely_goal"].get<int>(), a.value("expected_time_to_goal_s", 0.0));
  std::printf("%-10s", "stamp");
  for (const auto& id : a["history"]["goal_ids"])
    std::printf(" %8s", ("goal " + std::to_string(id.get<int>())).c_str());
  std::printf("\n");
  for (const auto& h : a["history"]["entries"]) {
    std::printf("%-10s", fixed(h["stamp"].get<double>(), 1).c_str());
    for (const auto& p : h["p"]) std::printf(" %8.3f", p.get<double>());
    std::printf("\n");
  }
}

void printGoals(const json& body) {
  std::printf("%-6s %-16s %8s %8s %8s\n", "id", "name", "x_m", "y_m", "radius_m");
  for (const auto& g : body["goals"])
    std::printf("%-6d %-16s %8.2f %8.2f %8.2f\n", g["id"].get<int>(), g["name"].get<std::string>().c_str(),
                g["position"][0].get<double>(), g["position"][1].get<double>(), g["radius"].get<double>());
}

void printCameras(const json& body) {
  std::printf("%-14s %-10s %-6s %8s %12s %10s\n", "id", "source", "status", "rate_hz", "last_stamp", "detections");
  for (const auto& c : body["cameras"])
    std::printf("%-14s %-10s %-6s %8.1f %12s %10d\n", c["id"].get<std::string>().c_str(),
                c["source"].get<std::string>().c_str(), c["status"].get<std::string>().c_str(),
                c["rate_hz"].get<double>(),
                c["last_stamp"].is_null() ? "-" : fixed(c["last_stamp"].get<double>(), 2).c_str(),
                c["last_detections"].get<int>());
}

// Goal id -> name, for readable lines; a goal added later shows as its id.
std::map<int, std::string> goalNames(const intent::client::Endpoint& endpoint) {
  std::map<int, std::string> names;
  intent::client::HttpRequest request;
  request.target = "/v1/goals";
  const auto r = intent::client::fetch(endpoint, request);
  const json body = json::parse(r.body, nullptr, false);
  if (r.status == 200 && body.is_object())
    for (const auto& g : body["goals"]) names[g["id"].get<int>()] = g["name"].get<std::string>();
  return names;
}

int watch(const intent::client::Endpoint& endpoint, bool as_json, std::optional<double> duration_s) {
  const auto names = goalNames(endpoint);
  const auto goalLabel = [&](int id) {
    const auto it = names.find(id);
    return it == names.end() ? "goal " + std::to_string(id) : it->second + " (" + std::to_string(id) + ")";
  };
  intent::client::WsClient ws(endpoint);
  std::map<std::string, int> goal_of;  // agent -> most likely goal, as last printed
  const auto start = std::chrono::steady_clock::now();
  const auto left = [&] {
    if (!duration_s) return std::chrono::milliseconds(5000);
    const auto elapsed = std::chrono::steady_clock::now() - start;
    const auto remaining = std::chrono::duration<double>(*duration_s) - elapsed;
    return std::chrono::duration_cast<std::chrono::milliseconds>(remaining);
  };
  while (!duration_s || left().count() > 0) {
    const auto message = ws.read(left());
    if (!message) {
      if (ws.closedByServer()) {
        std::cerr << "intentctl: the server closed the stream\n";
        return 1;
      }
      if (duration_s) break;  // ran out of time
      continue;
    }
    const json m = json::parse(*message, nullptr, false);
    if (!m.is_object() || m.value("type", "") != "tick") continue;
    const std::string stamp = fixed(m["stamp"].get<double>(), 1);
    std::map<std::string, int> now;
    for (const auto& a : m["agents"]) {
      const std::string id = a["id"];
      const int goal = a["most_likely_goal"];
      now[id] = goal;
      const auto before = goal_of.find(id);
      if (before != goal_of.end() && before->second == goal) continue;
      if (as_json) {
        std::cout << json{{"stamp", m["stamp"]}, {"event", before == goal_of.end() ? "appeared" : "goal"}, {"agent", a}}
                         .dump()
                  << "\n";
      } else {
        std::printf("t=%s %s %s %s %s p=%.2f at (%.2f, %.2f)\n", stamp.c_str(), id.c_str(),
                    a["kind"].get<std::string>().c_str(),
                    before == goal_of.end() ? "appeared, heading to" : "now heading to", goalLabel(goal).c_str(),
                    probabilityOf(a, goal), a["position"][0].get<double>(), a["position"][1].get<double>());
      }
    }
    for (const auto& [id, goal] : goal_of) {
      if (now.contains(id)) continue;
      if (as_json) std::cout << json{{"stamp", m["stamp"]}, {"event", "left"}, {"id", id}}.dump() << "\n";
      else std::printf("t=%s %s left\n", stamp.c_str(), id.c_str());
    }
    std::fflush(stdout);
    std::cout.flush();
    goal_of = std::move(now);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string url = std::getenv("INTENT_URL") ? std::getenv("INTENT_URL") : "http://127.0.0.1:8080";
  std::string id;
  bool as_json = false;
  std::optional<double> duration_s;
  CLI::App app{"intentctl: what a running intentd knows, as tables (or its JSON).", "intentctl"};
  app.require_subcommand(1);
  app.fallthrough();  // --url and --json also after the command
  app.add_option("--url", url, "the server (default $INTENT_URL or http://127.0.0.1:8080)");
  app.add_flag("--json", as_json, "print the server's JSON instead of a table");
  app.add_subcommand("agents", "every agent: position, velocity, most likely goal and its probability");
  app.add_subcommand("agent", "one agent with its recent posterior history")
      ->add_option("ID", id, "the agent")
      ->required();
  app.add_subcommand("goals", "the goal set");
  app.add_subcommand("cameras", "each camera's status, rate and last stamp");
  app.add_subcommand("watch",
                     "follow WS /v1/stream: a line whenever an agent appears, leaves or changes its most "
                     "likely goal")
      ->add_option("--duration", duration_s, "stop after S seconds")
      ->check(intent::cli::positive());
  if (const auto exit_code = intent::cli::parse(app, argc, argv)) return *exit_code;
  const std::string command = app.get_subcommands().front()->get_name();

  try {
    const auto endpoint = intent::client::parseUrl(url);
    if (command == "watch") return watch(endpoint, as_json, duration_s);
    std::string target;
    if (command == "agents") target = "/v1/agents";
    else if (command == "agent") target = "/v1/agents/" + id;
    else if (command == "goals") target = "/v1/goals";
    else  // cameras: require_subcommand(1) lets no other through
      target = "/v1/cameras";
    intent::client::HttpRequest request;
    request.target = target;
    const auto r = intent::client::fetch(endpoint, request);
    if (r.status != 200) return refused(r);
    const json body = json::parse(r.body);
    if (as_json) {
      std::cout << body.dump(2) << "\n";
      return 0;
    }
    if (command == "agents") printAgents(body);
    else if (command == "agent") printAgent(body);
    else if (command == "goals") printGoals(body);
    else printCameras(body);
  } catch (const std::invalid_argument& e) {
    return intent::cli::refuse("intentctl", e.what());
  } catch (const std::exception& e) {
    std::cerr << "intentctl: " << url << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
