#pragma once
/// \file SizeExpression.h
/// A size given as an expression of x and y (--size-expr), evaluated by muParser (Debian's libmuparser),
/// not by a parser of our own: its functions (sin, exp, sqrt, min, max, ...), operators and constants.

#include <memory>
#include <string>

#include "geometry/Point.h"

namespace harley {

class SizeExpression {
 public:
  /// Parses `text`; throws ImpossibleRequest "--size-expr "TEXT": PARSER'S MESSAGE" when muParser refuses it
  /// (a syntax error, an unknown name: only x and y are variables).
  explicit SizeExpression(std::string text);
  SizeExpression(SizeExpression&&) noexcept;
  SizeExpression& operator=(SizeExpression&&) noexcept;
  ~SizeExpression();

  /// The expression at p. Not thread-safe (the parser reads x and y from its own variables).
  double at(const Point2& p) const;
  const std::string& text() const { return text_; }

 private:
  struct Parser;
  std::string text_;
  std::unique_ptr<Parser> parser_;
};

}  // namespace harley
