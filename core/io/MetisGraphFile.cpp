// The METIS/Chaco .graph reader (MetisGraphFile.h). Lines are cut by hand, not by TextLines: an empty line
// is a vertex here, where the other formats skip it.
#include "io/MetisGraphFile.h"

#include <algorithm>
#include <charconv>
#include <limits>

#include "io/Lexer.h"
#include "util/Errors.h"

namespace harley {

namespace {

// Ids are 32-bit with kNoId (0xFFFFFFFF) kept free.
constexpr std::uint64_t kMaxVertices = std::numeric_limits<std::uint32_t>::max() - 1;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

class GraphLines {
 public:
  GraphLines(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  /// The next line (comment lines skipped, unless `withComments`); false at the end of the text.
  bool next(bool withComments = false) {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      line_ = text_.substr(pos_, end - pos_);
      pos_ = end < text_.size() ? end + 1 : text_.size();
      ++number_;
      std::size_t k = 0;
      while (k < line_.size() && isSpace(line_[k])) ++k;
      if (!withComments && k < line_.size() && line_[k] == '%') continue;
      split();
      return true;
    }
    return false;
  }
  bool isComment() const {
    std::size_t k = 0;
    while (k < line_.size() && isSpace(line_[k])) ++k;
    return k < line_.size() && line_[k] == '%';
  }
  std::size_t number() const { return number_; }
  const std::vector<std::string_view>& words() const { return words_; }

  /// Word i as a whole number in [low, high], `what` naming it in the message.
  std::uint64_t whole(std::size_t i, const std::string& what, std::uint64_t low, std::uint64_t high) const {
    const std::string_view w = words_[i];
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec == std::errc::result_out_of_range || (ec == std::errc() && end == w.data() + w.size() && v > high))
      fail(what + " \"" + std::string(w) + "\" is above " + std::to_string(high));
    if (ec != std::errc() || end != w.data() + w.size())
      fail(what + " must be a whole number, not \"" + std::string(w) + "\"");
    if (v < low) fail(what + " must be at least " + std::to_string(low) + ", not " + std::string(w));
    return v;
  }
  [[noreturn]] void fail(const std::string& message) const { throw InputError(name_, number_, message); }
  [[noreturn]] void failAt(std::size_t line, const std::string& message) const {
    throw InputError(name_, line, message);
  }

 private:
  void split() {
    words_.clear();
    std::size_t k = 0;
    while (k < line_.size()) {
      while (k < line_.size() && isSpace(line_[k])) ++k;
      const std::size_t start = k;
      while (k < line_.size() && !isSpace(line_[k])) ++k;
      if (k > start) words_.push_back(line_.substr(start, k - start));
    }
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0, number_ = 0;
  std::string_view line_;
  std::vector<std::string_view> words_;
};

struct Header {
  std::uint64_t vertices = 0, edges = 0;
  bool sizes = false, weights = false, edgeWeights = false;
  std::size_t line = 0;
};

Header readHeader(GraphLines& lines) {
  if (!lines.next()) lines.fail("the file is empty: a .graph file starts with \"n m [fmt [ncon]]\"");
  const auto& w = lines.words();
  if (w.size() < 2 || w.size() > 4)
    lines.fail("the header is \"n m [fmt [ncon]]\" (vertices, edges, format, constraints), not " +
               std::to_string(w.size()) + (w.size() == 1 ? " number" : " numbers"));
  Header h;
  h.line = lines.number();
  h.vertices = lines.whole(0, "the vertex count", 1, kMaxVertices);
  h.edges = lines.whole(1, "the edge count", 0, std::numeric_limits<std::uint32_t>::max() / 2);
  if (w.size() >= 3) {
    const std::string_view fmt = w[2];
    if (fmt.size() > 3 || fmt.find_first_not_of("01") != std::string_view::npos)
      lines.fail(
          "the format must be up to three digits 0 or 1 (vertex sizes, vertex weights, edge "
          "weights), not \"" +
          std::string(fmt) + "\"");
    const std::string digits = std::string(3 - fmt.size(), '0') + std::string(fmt);
    h.sizes = digits[0] == '1';
    h.weights = digits[1] == '1';
    h.edgeWeights = digits[2] == '1';
    if (h.edgeWeights)
      lines.fail("format " + std::string(fmt) +
                 " gives edge weights, which harley does not read: its partitioners count cut edges "
                 "(give the graph without them, format 0, 10 or 100)");
  }
  if (w.size() == 4) {
    const std::uint64_t ncon = lines.whole(3, "the number of vertex weights", 1, 1u << 20);
    if (!h.weights)
      lines.fail("the header gives " + std::string(w[3]) + " vertex weights, but format " +
                 std::string(w[2]) + " has none (its tens digit is 0)");
    if (ncon != 1)
      lines.fail("harley balances one weight per vertex, not " + std::to_string(ncon) +
                 " (a multi-constraint graph)");
  }
  return h;
}

// Vertex v's line: its size and weight when the format has them, then its neighbours (0-based into `row`).
void readVertex(GraphLines& lines, const Header& h, std::uint64_t v, std::uint32_t& weight,
                std::vector<std::uint32_t>& row) {
  const auto& w = lines.words();
  const std::string vertex = "vertex " + std::to_string(v + 1);
  std::size_t k = 0;
  if (h.sizes) {
    if (k >= w.size()) lines.fail(vertex + ": the line ends before the vertex's size");
    lines.whole(k++, vertex + "'s size", 0, std::numeric_limits<std::uint32_t>::max());
  }
  weight = 1;
  if (h.weights) {
    if (k >= w.size()) lines.fail(vertex + ": the line ends before the vertex's weight");
    weight = static_cast<std::uint32_t>(
        lines.whole(k++, vertex + "'s weight", 1, std::numeric_limits<std::uint32_t>::max()));
  }
  row.clear();
  for (; k < w.size(); ++k) {
    const std::uint64_t u =
        lines.whole(k, vertex + "'s neighbour", 0, std::numeric_limits<std::uint64_t>::max());
    if (u < 1 || u > h.vertices)
      lines.fail(vertex + " has a neighbour " + std::string(w[k]) + " out of range (vertices are 1 to " +
                 std::to_string(h.vertices) + ")");
    if (u == v + 1) lines.fail(vertex + " lists itself as a neighbour");
    row.push_back(static_cast<std::uint32_t>(u - 1));
  }
  std::sort(row.begin(), row.end());
  if (const auto twice = std::adjacent_find(row.begin(), row.end()); twice != row.end())
    lines.fail(vertex + " lists neighbour " + std::to_string(*twice + 1) + " twice");
}

}  // namespace

MetisGraph parseMetisGraph(std::string_view text, const std::string& name) {
  GraphLines lines(text, name);
  const Header h = readHeader(lines);
  MetisGraph g;
  g.edges = h.edges;
  // Rows grow as lines are read, so a header's n never allocates more than the file holds.
  std::vector<std::size_t> lineOf;
  std::vector<std::uint32_t> row;
  for (std::uint64_t v = 0; v < h.vertices; ++v) {
    if (!lines.next())
      lines.fail("the file ends after " + std::to_string(v) + (v == 1 ? " vertex line" : " vertex lines") +
                 "; the header (line " + std::to_string(h.line) + ") says " + std::to_string(h.vertices));
    std::uint32_t weight = 1;
    readVertex(lines, h, v, weight, row);
    if (g.adjacency.size() + row.size() > 2 * h.edges)
      lines.fail("the vertex lines list more than the header's " + std::to_string(h.edges) +
                 (h.edges == 1 ? " edge" : " edges") + " (each edge is listed from both ends)");
    g.adjacency.insert(g.adjacency.end(), row.begin(), row.end());
    g.offsets.push_back(static_cast<std::uint32_t>(g.adjacency.size()));
    g.weight.push_back(weight);
    lineOf.push_back(lines.number());
  }
  while (lines.next(true))
    if (!lines.isComment() && !lines.words().empty())
      lines.fail("a line after the last vertex: the header (line " + std::to_string(h.line) + ") says " +
                 std::to_string(h.vertices) + (h.vertices == 1 ? " vertex" : " vertices"));
  // Every edge from both ends: u in v's row needs v in u's.
  const std::uint32_t n = static_cast<std::uint32_t>(h.vertices);
  for (std::uint32_t v = 0; v < n; ++v)
    for (std::uint32_t k = g.offsets[v]; k < g.offsets[v + 1]; ++k) {
      const std::uint32_t u = g.adjacency[k];
      const auto first = g.adjacency.begin() + g.offsets[u], last = g.adjacency.begin() + g.offsets[u + 1];
      if (!std::binary_search(first, last, v))
        lines.failAt(lineOf[v], "vertex " + std::to_string(v + 1) + " lists " + std::to_string(u + 1) +
                                    " as a neighbour, but vertex " + std::to_string(u + 1) + " (line " +
                                    std::to_string(lineOf[u]) + ") does not list " + std::to_string(v + 1));
    }
  if (g.adjacency.size() != 2 * h.edges)
    lines.failAt(h.line, "the header says " + std::to_string(h.edges) + (h.edges == 1 ? " edge" : " edges") +
                             ", the vertex lines give " + std::to_string(g.adjacency.size() / 2));
  return g;
}

MetisGraph readMetisGraph(const std::string& path) {
  const InputText text(path);
  return parseMetisGraph(text.text(), path);
}

}  // namespace harley
