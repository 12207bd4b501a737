#pragma once
// A name table over the members of a parameter struct, so that one piece of code reads parameters from
// `(server_param (name value)...)` messages, from `server::name=value` arguments and from conf files,
// and writes them back in the server's format.
#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace pg {

// Parameters a newer server sends that this build does not know: kept verbatim, never lost.
using UnknownParams = std::map<std::string, std::string, std::less<>>;

template <class Owner>
struct ParamField {
  using Member = std::variant<int Owner::*, double Owner::*, bool Owner::*, std::string Owner::*>;
  std::string_view name;
  Member member;
  int since_version;  // the first protocol version whose clients receive it
};

template <class Owner>
class ParamTable {
 public:
  ParamTable(std::initializer_list<ParamField<Owner>> fields, bool keep_order = false) : fields_(fields) {
    if (!keep_order)
      std::sort(fields_.begin(), fields_.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  }
  const ParamField<Owner>* find(std::string_view name) const {
    for (const auto& f : fields_)
      if (f.name == name) return &f;
    return nullptr;
  }
  std::span<const ParamField<Owner>> fields() const { return fields_; }

 private:
  std::vector<ParamField<Owner>> fields_;
};

// Text <-> value conversions shared by every table (defined in param_table.cpp).
namespace param_text {
std::optional<int> toInt(std::string_view text);
std::optional<double> toDouble(std::string_view text);
std::optional<bool> toBool(std::string_view text);  // 0/1, true/false, on/off
std::string fromDouble(double v);                   // C++ ostream default: 6 significant digits
std::string quoted(const std::string& s);
std::string_view unquoted(std::string_view s);
}  // namespace param_text

// Sets one member from text. Returns an error message naming the parameter, or nullopt on success.
template <class Owner>
std::optional<std::string> setParam(Owner& owner, const ParamField<Owner>& field, std::string_view text) {
  const auto bad = [&](std::string_view what) {
    return std::optional<std::string>("parameter '" + std::string(field.name) + "': '" + std::string(text) +
                                      "' is not " + std::string(what));
  };
  return std::visit(
      [&](auto member) -> std::optional<std::string> {
        using T = std::remove_reference_t<decltype(owner.*member)>;
        if constexpr (std::is_same_v<T, int>) {
          const auto v = param_text::toInt(text);
          if (!v) return bad("an integer");
          owner.*member = *v;
        } else if constexpr (std::is_same_v<T, double>) {
          const auto v = param_text::toDouble(text);
          if (!v) return bad("a number");
          owner.*member = *v;
        } else if constexpr (std::is_same_v<T, bool>) {
          const auto v = param_text::toBool(text);
          if (!v) return bad("a boolean (0/1, true/false, on/off)");
          owner.*member = *v;
        } else {
          owner.*member = std::string(param_text::unquoted(text));
        }
        return std::nullopt;
      },
      field.member);
}

// The value as the server prints it: integers plain, booleans 0/1, reals with 6 significant digits,
// strings double-quoted.
template <class Owner>
std::string formatParam(const Owner& owner, const ParamField<Owner>& field) {
  return std::visit(
      [&](auto member) -> std::string {
        using T = std::remove_cvref_t<decltype(owner.*member)>;
        if constexpr (std::is_same_v<T, int>) return std::to_string(owner.*member);
        else if constexpr (std::is_same_v<T, double>) return param_text::fromDouble(owner.*member);
        else if constexpr (std::is_same_v<T, bool>) return (owner.*member) ? "1" : "0";
        else return param_text::quoted(owner.*member);
      },
      field.member);
}

// Collects warnings so that each unknown name is reported once per process part that owns it.
class ParamDiagnostics {
 public:
  using Sink = std::function<void(const std::string&)>;
  ParamDiagnostics() = default;
  explicit ParamDiagnostics(Sink sink) : sink_(std::move(sink)) {}

  void warnUnknown(std::string_view group, std::string_view name) {
    std::string key = std::string(group) + "::" + std::string(name);
    if (!warned_.insert(key).second) return;
    std::string msg = "unknown parameter " + key + " (kept, not used)";
    messages_.push_back(msg);
    if (sink_) sink_(msg);
  }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  Sink sink_;
  std::set<std::string, std::less<>> warned_;
  std::vector<std::string> messages_;
};

}  // namespace pg
