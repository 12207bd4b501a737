// soccer_server: our rcssserver-19-compatible simulator (see src/server/app/options.h for the CLI).
#include <iostream>
#include <string>
#include <vector>

#include "server/app/options.h"
#include "server/app/server_app.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  auto parsed = pg::server::parseServerOptions(args);
  if (!parsed.options) {
    std::cerr << "soccer_server: " << parsed.error << "\n\n" << pg::server::serverUsage();
    return 64;  // EX_USAGE
  }
  if (parsed.options->help) {
    std::cout << pg::server::serverUsage();
    return 0;
  }
  for (const std::string& w : parsed.options->warnings) std::cerr << "soccer_server: warning: " << w << '\n';
  pg::server::ServerApp app(std::move(*parsed.options), std::cout, std::cerr);
  if (auto error = app.start()) {
    std::cerr << "soccer_server: " << *error << '\n';
    return 69;  // EX_UNAVAILABLE
  }
  return app.run();
}
