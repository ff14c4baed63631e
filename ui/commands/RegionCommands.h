#pragma once
/// \file RegionCommands.h
/// Refinement and smoothing of a region as commands, so the Box and Lasso tools' Refine region and Smooth
/// region are commands as every other action:
///   refine-region box X0 Y0 X1 Y1 [min-angle DEG | aspect-ratio AR] [max-cells N]
///   refine-region polygon X Y X Y X Y ... [...]
///   smooth-region box X0 Y0 X1 Y1 [coefficient C] [iterations N]
///   smooth-region polygon X Y X Y X Y ... [...]
/// A box is given by two opposite corners, a polygon (the lasso) by three or more points in order (the
/// Region of core/edit/Region.h). What is not given is the refine (or smooth) settings', the Refinement (or
/// Smoothing) panel's: the target and measure, and the cell limit, which caps the new cells; what is given
/// becomes them. Each runs as a job (made on a copy, the step redone on the document: MainWindow::
/// startRegionEdit) and is one undo step; a refusal is the editor's (CommandRefusal::EditRefused).

#include <QStringList>

#include "edit/Region.h"

namespace harley::ui {

class CommandRegistry;
class MainWindow;

void registerRegionCommands(CommandRegistry& registry, MainWindow& window);

/// The words a region is written with after the command's name: `box X0 Y0 X1 Y1` or `polygon X Y ...`,
/// each number the shortest text that reads back as the same double.
QStringList regionCommandWords(const Region& region);

}  // namespace harley::ui
