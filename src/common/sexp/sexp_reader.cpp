#include "common/sexp/sexp_reader.h"

namespace pg::sexp {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool endsAtom(char c) { return isSpace(c) || c == '(' || c == ')' || c == '"' || c == '\0'; }

}  // namespace

NodeKind Node::kind() const { return doc_->nodes_[static_cast<std::size_t>(index_)].kind; }

std::string_view Node::text() const {
  if (!valid()) return {};
  const auto& e = doc_->nodes_[static_cast<std::size_t>(index_)];
  return doc_->text_.substr(e.begin, e.length);
}

std::size_t Node::position() const {
  return valid() ? doc_->nodes_[static_cast<std::size_t>(index_)].begin : 0;
}

std::size_t Node::size() const {
  return valid() ? static_cast<std::size_t>(doc_->nodes_[static_cast<std::size_t>(index_)].child_count) : 0;
}

Node Node::first() const {
  if (!valid()) return {};
  const std::int32_t c = doc_->nodes_[static_cast<std::size_t>(index_)].first_child;
  return c < 0 ? Node() : Node(doc_, c);
}

Node Node::next() const {
  if (!valid()) return {};
  const std::int32_t s = doc_->nodes_[static_cast<std::size_t>(index_)].next_sibling;
  return s < 0 ? Node() : Node(doc_, s);
}

Node Node::child(std::size_t i) const {
  Node n = first();
  while (n.valid() && i-- > 0) n = n.next();
  return n;
}

std::string_view Node::head() const {
  const Node f = first();
  return f.isAtom() ? f.text() : std::string_view();
}

std::optional<double> Node::toDouble() const { return isAtom() ? parseDouble(text()) : std::nullopt; }
std::optional<long long> Node::toInt() const { return isAtom() ? parseInt(text()) : std::nullopt; }

std::int32_t Document::append(NodeKind kind, std::size_t begin, std::size_t length, std::int32_t parent,
                              std::int32_t& last_child_of_parent) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back(Entry{kind, static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(length)});
  auto& p = nodes_[static_cast<std::size_t>(parent)];
  if (last_child_of_parent < 0) p.first_child = index;
  else nodes_[static_cast<std::size_t>(last_child_of_parent)].next_sibling = index;
  ++p.child_count;
  last_child_of_parent = index;
  return index;
}

std::optional<ParseError> Document::parse(std::string_view text) {
  nodes_.clear();
  open_.clear();
  last_child_.clear();
  text_ = text;
  if (text.size() > 0xffffffffu) return ParseError{0, "message too long"};

  nodes_.push_back(Entry{NodeKind::List, 0, 0});  // the virtual root
  open_.push_back(0);
  last_child_.push_back(-1);

  const auto fail = [this](std::size_t pos, std::string_view why) {
    nodes_.clear();
    return std::optional<ParseError>(ParseError{pos, why});
  };

  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (isSpace(c)) { ++i; continue; }
    if (c == '\0') {
      // The server ends every datagram with one NUL; accept only NULs and spaces after it.
      for (std::size_t j = i; j < n; ++j)
        if (text[j] != '\0' && !isSpace(text[j])) return fail(j, "data after NUL byte");
      break;
    }
    if (c == '(') {
      if (open_.size() > kMaxDepth) return fail(i, "nesting too deep");
      const std::int32_t idx = append(NodeKind::List, i, 0, open_.back(), last_child_.back());
      open_.push_back(idx);
      last_child_.push_back(-1);
      ++i;
    } else if (c == ')') {
      if (open_.size() <= 1) return fail(i, "unbalanced ')'");
      open_.pop_back();
      last_child_.pop_back();
      ++i;
    } else if (c == '"') {
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string_view::npos) return fail(i, "unterminated string");
      append(NodeKind::String, i + 1, close - i - 1, open_.back(), last_child_.back());
      i = close + 1;
    } else {
      const std::size_t start = i;
      while (i < n && !endsAtom(text[i])) ++i;
      append(NodeKind::Atom, start, i - start, open_.back(), last_child_.back());
    }
  }
  if (open_.size() != 1) return fail(n, "missing ')'");
  if (nodes_[0].child_count == 0) return fail(0, "empty message");
  return std::nullopt;
}

std::optional<double> parseDouble(std::string_view text) {
  // Validate the grammar first: from_chars alone would also accept "inf", "nan" and hex floats.
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && text[i] == '-') ++i;
  std::size_t digits = 0;
  while (i < n && text[i] >= '0' && text[i] <= '9') { ++i; ++digits; }
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && text[i] >= '0' && text[i] <= '9') { ++i; ++digits; }
  }
  if (digits == 0) return std::nullopt;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < n && text[i] >= '0' && text[i] <= '9') { ++i; ++exp_digits; }
    if (exp_digits == 0) return std::nullopt;
  }
  if (i != n) return std::nullopt;
  double value = 0.0;
  const auto res = std::from_chars(text.data(), text.data() + n, value);
  if (res.ec == std::errc::result_out_of_range) return std::nullopt;
  if (res.ec != std::errc() || res.ptr != text.data() + n) {
    // from_chars rejects a leading '.' before a digit on some libraries; retry with "0" prefixed.
    char buf[64];
    if (n + 2 > sizeof buf) return std::nullopt;
    std::size_t k = 0;
    std::size_t j = 0;
    if (text[0] == '-') buf[k++] = text[j++];
    buf[k++] = '0';
    for (; j < n; ++j) buf[k++] = text[j];
    const auto r2 = std::from_chars(buf, buf + k, value);
    if (r2.ec != std::errc() || r2.ptr != buf + k) return std::nullopt;
  }
  return value;
}

std::optional<long long> parseInt(std::string_view text) {
  long long value = 0;
  if (text.empty()) return std::nullopt;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace pg::sexp
