#include "size/SizeExpression.h"

#include <muParser.h>

#include "util/Errors.h"

namespace harley {

struct SizeExpression::Parser {
  mu::Parser parser;
  double x = 0.0, y = 0.0;
};

SizeExpression::SizeExpression(std::string text)
    : text_(std::move(text)), parser_(std::make_unique<Parser>()) {
  try {
    parser_->parser.DefineVar("x", &parser_->x);
    parser_->parser.DefineVar("y", &parser_->y);
    parser_->parser.SetExpr(text_);
    parser_->parser.Eval();  // muParser parses on the first evaluation: an error shows here, not later
  } catch (const mu::Parser::exception_type& e) {
    throw ImpossibleRequest("--size-expr \"" + text_ + "\": " + e.GetMsg());
  }
}

SizeExpression::SizeExpression(SizeExpression&&) noexcept = default;
SizeExpression& SizeExpression::operator=(SizeExpression&&) noexcept = default;
SizeExpression::~SizeExpression() = default;

double SizeExpression::at(const Point2& p) const {
  parser_->x = p.x;
  parser_->y = p.y;
  try {
    return parser_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw ImpossibleRequest("--size-expr \"" + text_ + "\": " + e.GetMsg());
  }
}

}  // namespace harley
