#pragma once
// A reader for the S-expressions of the rcssserver protocol, e.g. `(see 12 ((f c) 8.7 1 -0 -0.3))`.
//
// Design: a Document owns a flat node array that is reused across parse() calls, so once it has grown
// to the size of the largest message no token allocates. Nodes refer into the caller's text by offset;
// the text must outlive the nodes. Errors never throw: parse() returns the byte position and a reason,
// so a receive loop can log a malformed datagram and go on.
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <string_view>
#include <vector>

namespace pg::sexp {

enum class NodeKind : std::uint8_t { List, Atom, String };

struct ParseError {
  std::size_t position;     // byte offset into the text
  std::string_view reason;  // a static string
};

class Document;

// A cheap handle to one node of a Document.
class Node {
 public:
  Node() = default;

  bool valid() const { return doc_ != nullptr; }
  NodeKind kind() const;
  bool isList() const { return valid() && kind() == NodeKind::List; }
  bool isAtom() const { return valid() && kind() == NodeKind::Atom; }
  bool isString() const { return valid() && kind() == NodeKind::String; }

  // Atom text, or the contents of a string without its quotes; empty for a list.
  std::string_view text() const;
  // Byte offset of the node in the parsed text (for error messages).
  std::size_t position() const;

  // Children of a list (empty for atoms).
  std::size_t size() const;
  Node child(std::size_t i) const;   // an invalid Node past the end
  Node first() const;                // the first child, invalid if none
  Node next() const;                 // the next sibling, invalid if none
  // The text of the first child when it is an atom: the "name" of `(name ...)`; empty otherwise.
  std::string_view head() const;

  // Numeric conversions; nullopt when the node is not an atom holding exactly such a number.
  std::optional<double> toDouble() const;
  std::optional<long long> toInt() const;

  class iterator;
  iterator begin() const;
  iterator end() const;

 private:
  friend class Document;
  Node(const Document* doc, std::int32_t index) : doc_(doc), index_(index) {}
  const Document* doc_ = nullptr;
  std::int32_t index_ = -1;
};

// Forward iteration over the children of a list: `for (Node c : list) ...`.
class Node::iterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = Node;
  using difference_type = std::ptrdiff_t;
  using pointer = void;
  using reference = Node;
  iterator() = default;
  explicit iterator(Node n) : node_(n) {}
  Node operator*() const { return node_; }
  iterator& operator++() { node_ = node_.next(); return *this; }
  iterator operator++(int) { iterator t = *this; ++*this; return t; }
  bool operator==(const iterator& o) const { return node_.doc_ == o.node_.doc_ && node_.index_ == o.node_.index_; }

 private:
  Node node_;
};
inline Node::iterator Node::begin() const { return iterator(first()); }
inline Node::iterator Node::end() const { return iterator(); }

class Document {
 public:
  // Bounds that keep a hostile datagram from costing more than a normal one.
  static constexpr std::size_t kMaxDepth = 64;

  // Parses `text`, which may hold several top-level expressions (a client datagram such as
  // `(turn 30)(done)`). Trailing NUL bytes and whitespace are accepted. On error the document is
  // empty and the error says where reading stopped.
  std::optional<ParseError> parse(std::string_view text);

  // The virtual root list whose children are the top-level expressions.
  Node root() const { return nodes_.empty() ? Node() : Node(this, 0); }
  // The first top-level expression (what a server message is).
  Node top() const { return root().first(); }
  std::string_view source() const { return text_; }

 private:
  friend class Node;
  struct Entry {
    NodeKind kind;
    std::uint32_t begin;   // offset of the token (for strings: after the opening quote)
    std::uint32_t length;  // length of the token text (lists: 0)
    std::int32_t first_child = -1;
    std::int32_t next_sibling = -1;
    std::int32_t child_count = 0;
  };
  std::int32_t append(NodeKind kind, std::size_t begin, std::size_t length, std::int32_t parent,
                      std::int32_t& last_child_of_parent);

  std::string_view text_;
  std::vector<Entry> nodes_;
  std::vector<std::int32_t> open_;       // stack of open lists
  std::vector<std::int32_t> last_child_; // last child of each open list, parallel to open_
};

// Parses a number exactly as the server prints or accepts it: optional '-', digits, optional
// fraction, optional exponent (`-0`, `8000`, `1e-05`, `.5`). Anything else gives nullopt.
std::optional<double> parseDouble(std::string_view text);
std::optional<long long> parseInt(std::string_view text);

}  // namespace pg::sexp
