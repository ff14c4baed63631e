#pragma once
/// \file SettingsBinding.h
/// Binds a panel to one operation's settings in the window's OperationSettings (model/OperationSettings.h):
/// the panel shows them now and after every change of them, and an edit of its controls writes them. The
/// panel has `showSettings(const S&)` and the signal `settingsEdited(const S&)`.

#include <QObject>
#include <memory>

#include "model/OperationSettings.h"

namespace harley::ui {

template <class Panel, class S>
void bindSettings(Panel* panel, OperationSettings* settings, const S& (OperationSettings::*get)() const,
                  void (OperationSettings::*set)(const S&), void (OperationSettings::*changed)(),
                  void (Panel::*edited)(const S&)) {
  panel->showSettings((settings->*get)());
  // The panel's own edit is shown already: setting its controls again would disturb the typing (a number
  // box being typed into would be rewritten with its value so far).
  auto fromPanel = std::make_shared<bool>(false);
  QObject::connect(panel, edited, settings, [settings, set, fromPanel](const S& s) {
    *fromPanel = true;
    (settings->*set)(s);
    *fromPanel = false;
  });
  QObject::connect(settings, changed, panel, [panel, settings, get, fromPanel] {
    if (!*fromPanel) panel->showSettings((settings->*get)());
  });
}

}  // namespace harley::ui
