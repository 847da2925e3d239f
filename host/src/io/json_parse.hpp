#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ssao/error.hpp"

namespace ssao {

// nlohmann::json::parse with messages for people: a syntax error or a number out of range
// throws ssao::Error naming the key it happened at, e.g. `"near" is out of range (1e999; ...)`
// or `not valid JSON (syntax error ...) at "cam_to_world[1]"`, without the library's tags.
inline nlohmann::json parseJson(const std::string& text) {
  using nlohmann::json;
  struct Level {
    bool array;
    std::string key;
    size_t index = 0;
  };
  std::vector<Level> levels;
  const auto where = [&] {
    std::string path;
    for (const Level& l : levels) {
      if (l.array)
        path += "[" + std::to_string(l.index) + "]";
      else if (!l.key.empty())
        path += (path.empty() ? "" : ".") + l.key;
    }
    return path;
  };
  const auto untagged = [](const std::string& message) {
    const size_t tag_end = message.find("] ");
    return tag_end == std::string::npos ? message : message.substr(tag_end + 2);
  };
  const json::parser_callback_t track = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        levels.push_back({event == json::parse_event_t::array_start, "", 0});
        break;
      case json::parse_event_t::key:
        if (!levels.empty()) levels.back().key = parsed.get<std::string>();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!levels.empty()) levels.pop_back();
        [[fallthrough]];
      case json::parse_event_t::value:
        if (!levels.empty() && levels.back().array) ++levels.back().index;
        break;
    }
    return true;
  };
  try {
    return json::parse(text, track);
  } catch (const json::parse_error& e) {
    const std::string at = where();
    throw Error("not valid JSON (" + untagged(e.what()) + ")" +
                (at.empty() ? "" : " at \"" + at + "\""));
  } catch (const json::out_of_range& e) {
    // "number overflow parsing '1e999'": keep the number.
    const std::string message = untagged(e.what());
    const size_t open = message.find('\'');
    const size_t close = message.rfind('\'');
    const std::string number = open != std::string::npos && close > open
                                   ? message.substr(open + 1, close - open - 1)
                                   : message;
    const std::string at = where();
    throw Error((at.empty() ? "a number" : "\"" + at + "\"") + " is out of range (" + number +
                "; the largest is 1.8e308)");
  }
}

}  // namespace ssao
