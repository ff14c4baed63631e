#include "commands/CommandRegistry.h"

#include <QEventLoop>
#include <QPointer>
#include <optional>

#include "commands/CommandLine.h"
#include "model/EngineJob.h"

namespace harley::ui {

namespace {

// Calls `then` once with the way the job's current run ends. The connections live as long as `context`.
void onJobEnd(EngineJob* job, QObject* context, std::function<void(const JobEnd&)> then) {
  auto fire = std::make_shared<std::function<void(const JobEnd&)>>(std::move(then));
  const auto once = [fire](const JobEnd& end) {
    if (!*fire) return;
    const auto f = std::move(*fire);
    *fire = {};
    f(end);
  };
  QObject::connect(job, &EngineJob::finished, context, [once](const QString& title) {
    once({JobEnd::Kind::Finished, title, {}});
  });
  QObject::connect(job, &EngineJob::failed, context, [once](const QString& title, const QString& message) {
    once({JobEnd::Kind::Failed, title, message});
  });
  QObject::connect(job, &EngineJob::cancelled, context, [once](const QString& title) {
    once({JobEnd::Kind::Cancelled, title, {}});
  });
}

}  // namespace

CommandRegistry::CommandRegistry(EngineJob* job, QObject* parent) : QObject(parent), job_(job) {
  Command help;
  help.name = QStringLiteral("help");
  help.params = {CommandParam::file(QStringLiteral("COMMAND")).orNot()};
  help.help = tr("Lists the commands, or shows one command's arguments and what it does.");
  help.whileBusy = true;
  help.run = [this](const CommandArgs& a) -> CommandResult {
    const QString name = a.text(QStringLiteral("COMMAND"));
    if (!name.isEmpty() && !find(name))
      return CommandResult::failed(tr("no command '%1' (help lists them)").arg(name));
    return CommandResult::ok(helpText(name));
  };
  add(std::move(help));
}

QString CommandRegistry::busyMessage() {
  return tr("wait for the running operation to finish, or cancel it (cancel)");
}

CommandResult CommandRegistry::refusalNow(const Command& command) const {
  if (!command.whileBusy && job_->isRunning())
    return CommandResult::refused(CommandRefusal::Busy, busyMessage());
  return CommandResult::ok();
}

bool CommandRegistry::mayRunNow(const QString& name) const {
  const auto c = find(name);
  return c && c->unavailable.isEmpty() && !refusalNow(*c).failedNow();
}

void CommandRegistry::add(Command command) {
  const QString name = command.name;
  commands_[name] = std::make_shared<const Command>(std::move(command));
}

void CommandRegistry::addUnavailable(const QString& name, std::vector<CommandParam> params,
                                     const QString& help, const QString& why) {
  Command c;
  c.name = name;
  c.params = std::move(params);
  c.help = help;
  c.unavailable = why;
  add(std::move(c));
}

std::shared_ptr<const Command> CommandRegistry::find(const QString& name) const {
  const auto it = commands_.find(name);
  return it == commands_.end() ? nullptr : it->second;
}

QStringList CommandRegistry::names() const {
  QStringList out;
  for (const auto& [name, command] : commands_) out << name;
  return out;
}

bool CommandRegistry::isAvailable(const QString& name) const {
  const auto c = find(name);
  return c && c->unavailable.isEmpty();
}

ParsedCommand CommandRegistry::parse(const QString& line) const {
  const LineWords split = splitCommandLine(line);
  ParsedCommand p;
  p.text = line.trimmed();
  if (!split.error.isEmpty()) {
    p.name = split.words.isEmpty() ? line.trimmed().section(' ', 0, 0) : split.words.first();
    p.error = split.error;
    return p;
  }
  if (split.words.isEmpty()) {
    p.empty = true;
    return p;
  }
  ParsedCommand q = parse(split.words.first(), split.words.mid(1));
  q.text = p.text;
  return q;
}

ParsedCommand CommandRegistry::parse(const QString& name, const QStringList& arguments) const {
  ParsedCommand p;
  p.name = name;
  QStringList quoted{name};
  for (const QString& a : arguments) quoted << quoteCommandWord(a);
  p.text = quoted.join(' ');
  p.command = find(name);
  if (!p.command) {
    p.error = tr("unknown command (help lists the commands)");
    return p;
  }
  p.error = parseCommandArguments(*p.command, arguments, p.args);
  return p;
}

CommandResult CommandRegistry::execute(const ParsedCommand& command) {
  if (command.empty) return CommandResult::ok();
  if (!command.error.isEmpty()) return CommandResult::failed(command.error);
  if (!command.command->unavailable.isEmpty())
    return CommandResult::failed(tr("not available yet: %1").arg(command.command->unavailable));
  if (const CommandResult busy = refusalNow(*command.command); busy.failedNow()) return busy;
  CommandArgs args = command.args;
  args.setSource(command.source);
  CommandResult r = command.command->run(args);
  if (r.startedJob() && !job_->isRunning()) {
    // A handler that says it started a job must have: a result nobody completes would hang the batch.
    return CommandResult::failed(tr("the operation did not start"));
  }
  return r;
}

void CommandRegistry::run(const ParsedCommand& command, std::function<void(const CommandResult&)> done) {
  if (command.empty) return;
  emit commandStarted(command.text, command.where);
  CommandResult r = execute(command);
  if (!r.startedJob()) {
    emit commandFinished(command.text, command.where, r);
    if (done) done(r);
    return;
  }
  // The context dies at the first end, taking its connections with it (before the command's caller goes
  // on: no handler is left connected to the job).
  auto* context = new QObject(this);
  QPointer<QObject> guard(context);
  const QString text = command.text, where = command.where;
  onJobEnd(job_, context,
           [this, guard, text, where, complete = r.complete, done = std::move(done)](const JobEnd& end) {
             delete guard.data();
             const CommandResult final = complete(end);
             emit commandFinished(text, where, final);
             if (done) done(final);
           });
}

CommandResult CommandRegistry::runToEnd(const ParsedCommand& command) {
  if (command.empty) return CommandResult::ok();
  std::optional<CommandResult> final;
  QEventLoop loop;
  run(command, [&final, &loop](const CommandResult& r) {
    final = r;
    loop.quit();
  });
  if (!final) loop.exec();
  return *final;
}

QString CommandRegistry::helpText(const QString& name) const {
  if (!name.isEmpty()) {
    const auto c = find(name);
    if (!c) return {};
    QString text = c->syntax() + "\n  " + c->help;
    if (!c->unavailable.isEmpty()) text += "\n  " + tr("(not available yet: %1)").arg(c->unavailable);
    return text;
  }
  QStringList lines{tr("Commands (help COMMAND tells more):")};
  for (const auto& [n, c] : commands_)
    lines << "  " + c->syntax() + (c->unavailable.isEmpty() ? QString() : tr("   (not available yet)"));
  return lines.join('\n');
}

}  // namespace harley::ui
