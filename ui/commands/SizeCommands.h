#pragma once
/// \file SizeCommands.h
/// The size field's commands (issue 19) on the window's CommandRegistry, behind the Size panel, the console
/// and batch mode. Each part takes the value harley's flag of the same name takes, parsed by the one parser
/// (core/size/SizeSpecText.h): `size-max H`, `size-min H`, `attractor curve:K:HMIN:D1:HMAX:D2`, `size-box
/// X0,Y0,X1,Y1:H:W`, `size-disc X,Y,R:H:W`, `size-expr "EXPR"`, `curve-spacing K:H`, `grading R`; and
/// `size-field FILE` (the parts of a size-field file, replacing the settings'), `save-size-field FILE`,
/// `clear-size`, `refine-size [aspect-ratio|min-angle TARGET] [max-cells N]` (the pipeline's refine with
/// the field and the refine settings' targets). A part refused (a size <= 0, a ratio below 1, a curve the
/// document does not have) fails naming the option and the curve, and the settings stay as they were.

namespace harley::ui {

class CommandRegistry;
class MainWindow;

void registerSizeCommands(CommandRegistry& registry, MainWindow& window);

}  // namespace harley::ui
