#pragma once
// An in-process soccer_server on ephemeral ports, run on its own thread for protocol tests.
#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "server/app/options.h"
#include "server/app/server_app.h"

namespace pg::server::testing {

class TestServer {
 public:
  explicit TestServer(std::vector<std::string> args) {
    std::vector<std::string> all = {"server::port=0", "server::coach_port=0", "server::olcoach_port=0",
                                    "server::game_logging=false", "server::text_logging=false",
                                    "--pregame-pause-ms", "2"};
    all.insert(all.end(), args.begin(), args.end());
    auto parsed = parseServerOptions(all);
    if (!parsed.options) throw std::runtime_error(parsed.error);
    app_ = std::make_unique<ServerApp>(std::move(*parsed.options), out_, err_);
    if (auto e = app_->start()) throw std::runtime_error(*e);
    thread_ = std::thread([this] { exit_code_ = app_->run(); });
  }
  ~TestServer() { stop(); }

  // Ends the game (if it has not ended by itself) and waits for the server thread.
  void stop() {
    if (!thread_.joinable()) return;
    app_->requestStop();
    thread_.join();
  }
  // Waits for a server that ends by itself (auto mode).
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  int port() const { return app_->playerPort(); }
  int trainerPort() const { return app_->trainerPort(); }
  int onlineCoachPort() const { return app_->onlineCoachPort(); }
  ServerApp& app() { return *app_; }
  // Only after stop()/join().
  std::string out() const { return out_.str(); }
  std::string err() const { return err_.str(); }
  int exitCode() const { return exit_code_; }

 private:
  std::ostringstream out_, err_;
  std::unique_ptr<ServerApp> app_;
  std::thread thread_;
  int exit_code_ = -1;
};

}  // namespace pg::server::testing
