#include "command.hpp"

#include <iostream>

namespace benderlab::cli {

Command run_command() {
  return {"run", "Run the default virtual bender-element test on the built-in scene",
          [](CLI::App& sub) -> Action {
            auto json = std::make_shared<bool>(false);
            sub.add_flag("--json", *json, "Print one JSON object on stdout");
            return [json] {
              std::cout << (*json ? "{}\n" : "placeholder\n");
              return 0;
            };
          }};
}

} // namespace benderlab::cli
