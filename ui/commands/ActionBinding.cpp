#include "commands/ActionBinding.h"

#include <QAbstractButton>
#include <QAction>
#include <QVariant>

#include "commands/CommandLine.h"

namespace harley::ui {

void nameCommand(QObject* trigger, const QString& name, const QStringList& arguments, bool asks) {
  trigger->setProperty(kCommandProperty, name);
  trigger->setProperty(kCommandArgumentsProperty, arguments);
  trigger->setProperty(kCommandAsksProperty, asks);
}

void bindCommand(QAction* action, const RunCommand& run, const QString& name, const QStringList& arguments) {
  nameCommand(action, name, arguments);
  QObject::connect(action, &QAction::triggered, action, [run, name, arguments] { run(name, arguments); });
}

void bindCommand(QAbstractButton* button, const RunCommand& run, const QString& name,
                 const QStringList& arguments) {
  nameCommand(button, name, arguments);
  QObject::connect(button, &QAbstractButton::clicked, button,
                   [run, name, arguments] { run(name, arguments); });
}

void bindToggleCommand(QAction* action, const RunCommand& run, const QString& name,
                       const QStringList& arguments) {
  nameCommand(action, name, arguments);
  action->setProperty(kCommandToggleProperty, true);
  QObject::connect(action, &QAction::triggered, action, [run, name, arguments](bool checked) {
    run(name, QStringList(arguments) << (checked ? QStringLiteral("on") : QStringLiteral("off")));
  });
}

void markNotACommand(QObject* control, const QString& why) {
  control->setProperty(kNotACommandProperty, why);
}

QString boundCommandLine(const QObject* trigger, bool checked) {
  const QString name = trigger->property(kCommandProperty).toString();
  if (name.isEmpty() || trigger->property(kCommandAsksProperty).toBool()) return name;
  QStringList words{name};
  for (const QString& a : trigger->property(kCommandArgumentsProperty).toStringList())
    words << quoteCommandWord(a);
  if (trigger->property(kCommandToggleProperty).toBool()) words << (checked ? "on" : "off");
  return words.join(' ');
}

}  // namespace harley::ui
