#pragma once
/// \file Command.h
/// One studio command of the command language (see CommandRegistry.h): its name, its arguments as data (so
/// the parser checks them and the help text is made from them), its help, and its handler. The handler takes
/// the parsed arguments and returns a CommandResult: done, failed with a message, or started an engine job
/// whose end (a typed JobEnd) the caller waits for and hands to the result's `complete` for the final word.

#include <QString>
#include <QStringList>
#include <QVariant>
#include <functional>
#include <limits>
#include <map>
#include <vector>

namespace harley::ui {

/// How the engine job a command started ended: the runner decides by the kind, never by the message.
struct JobEnd {
  enum class Kind { Finished, Failed, Cancelled };
  Kind kind = Kind::Finished;
  QString title;    ///< the job's title ("Refine")
  QString message;  ///< for Failed: the engine's message
};

/// Who runs a command: a handler that may ask a question (open with unexported changes) asks a person and
/// never a script.
enum class CommandSource {
  Window,   ///< a menu item, a button, an editing tool, a dialog (someone at the window)
  Console,  ///< a line typed in the console (someone at the window)
  Script,   ///< a commands file or the batch flags: nobody to ask
};

/// Why a failed command did not run, as data for its invoker (which never reads the message for it).
enum class CommandRefusal {
  None,               ///< an ordinary failure (an error)
  Cancelled,          ///< the person asked chose Cancel: nothing changed
  UnexportedChanges,  ///< a script's open would drop unexported changes (`open --discard` would)
  EditRefused,        ///< the mesh editor refused the edit (its reason in the message); nothing changed
  Busy,               ///< an engine job runs and the command waits for none (the registry's one answer)
  NotApplicable,      ///< what the command works on is not there (colour-by part without a partition, ...)
};

/// What a command did.
struct CommandResult {
  enum class Status {
    Ok,       ///< done
    Failed,   ///< not done (or failed); `message` says why
    Started,  ///< an engine job is running; `complete` gives the final result from its end
  };
  Status status = Status::Ok;
  QString output;                                 ///< what the command reports (for Started: what it started)
  QString message;                                ///< for Failed: what is wrong
  CommandRefusal refusal = CommandRefusal::None;  ///< for Failed: why, when it was a refusal
  bool quit = false;                              ///< the session ends after this command (quit)
  /// For Started: the command's final result from the way its job ended (called on the GUI thread once).
  std::function<CommandResult(const JobEnd&)> complete;

  static CommandResult ok(const QString& output = {}) {
    CommandResult r;
    r.output = output;
    return r;
  }
  static CommandResult failed(const QString& message) {
    CommandResult r;
    r.status = Status::Failed;
    r.message = message;
    return r;
  }
  static CommandResult refused(CommandRefusal why, const QString& message) {
    CommandResult r = failed(message);
    r.refusal = why;
    return r;
  }
  static CommandResult started(const QString& output, std::function<CommandResult(const JobEnd&)> complete) {
    CommandResult r;
    r.status = Status::Started;
    r.output = output;
    r.complete = std::move(complete);
    return r;
  }
  static CommandResult endSession() {
    CommandResult r;
    r.quit = true;
    return r;
  }
  bool failedNow() const { return status == Status::Failed; }
  bool startedJob() const { return status == Status::Started; }
};

/// One argument of a command, as data: what kind of word it takes and its bounds. Positional arguments come
/// first, in order (optional ones only after the required ones); keyword arguments (`max-cells N`) and flags
/// (`--force`, no value) follow in any order.
struct CommandParam {
  enum class Kind { Choice, Real, Integer, File, Flag };
  Kind kind = Kind::Real;
  QString name;         ///< as the syntax shows it: TARGET, FILE
  QStringList choices;  ///< Choice: the words it takes
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool optional = false;
  QString keyword;  ///< non-empty: written `keyword VALUE` after the positional arguments (always optional)
  bool joined = false;  ///< an optional positional given exactly when the one before it is (`MEASURE TARGET`)
  bool repeated = false;  ///< the last positional: takes every word up to the first keyword (`X Y ...`)

  static CommandParam choice(const QString& name, const QStringList& words) {
    CommandParam p;
    p.kind = Kind::Choice;
    p.name = name;
    p.choices = words;
    return p;
  }
  static CommandParam real(const QString& name, double lo, double hi) {
    CommandParam p;
    p.kind = Kind::Real;
    p.name = name;
    p.min = lo;
    p.max = hi;
    return p;
  }
  static CommandParam integer(const QString& name, double lo, double hi) {
    CommandParam p = real(name, lo, hi);
    p.kind = Kind::Integer;
    return p;
  }
  /// A word standing alone (`--discard`), anywhere among the arguments; always optional.
  static CommandParam flag(const QString& word) {
    CommandParam p;
    p.kind = Kind::Flag;
    p.name = word;
    p.keyword = word;
    p.optional = true;
    return p;
  }
  static CommandParam file(const QString& name = QStringLiteral("FILE")) {
    CommandParam p;
    p.kind = Kind::File;
    p.name = name;
    return p;
  }
  CommandParam orNot() const {
    CommandParam p = *this;
    p.optional = true;
    return p;
  }
  CommandParam withPrevious() const {
    CommandParam p = orNot();
    p.joined = true;
    return p;
  }
  /// The last positional taking one or more words (each checked as this kind), as a list.
  CommandParam many() const {
    CommandParam p = *this;
    p.repeated = true;
    return p;
  }
  CommandParam after(const QString& word) const {
    CommandParam p = *this;
    p.keyword = word;
    p.optional = true;
    return p;
  }
  /// The key the value is found under in CommandArgs: the keyword, or the name.
  QString key() const { return keyword.isEmpty() ? name : keyword; }
  /// As the help shows it: `maxmin|minmax`, `TARGET`, `max-cells N`.
  QString usage() const;
};

/// The checked arguments of one command, by CommandParam::key(): Choice and File as text, Real as double,
/// Integer as qlonglong, a Flag present or not; and who runs the command.
class CommandArgs {
 public:
  void set(const QString& key, const QVariant& value) { values_[key] = value; }
  bool has(const QString& key) const { return values_.count(key) != 0; }
  bool flag(const QString& word) const { return has(word); }
  CommandSource source() const { return source_; }
  void setSource(CommandSource source) { source_ = source; }
  QString text(const QString& key) const { return value(key).toString(); }
  double real(const QString& key) const { return value(key).toDouble(); }
  qlonglong integer(const QString& key) const { return value(key).toLongLong(); }
  /// A repeated parameter's words (CommandParam::many), as given.
  QStringList words(const QString& key) const { return value(key).toStringList(); }
  /// The same as numbers (a repeated Real).
  std::vector<double> reals(const QString& key) const {
    std::vector<double> out;
    for (const QString& w : words(key)) out.push_back(w.toDouble());
    return out;
  }

 private:
  QVariant value(const QString& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? QVariant() : it->second;
  }
  std::map<QString, QVariant> values_;
  CommandSource source_ = CommandSource::Window;
};

struct Command {
  QString name;
  std::vector<CommandParam> params;
  QString help;   ///< one or two sentences for `help` and the console
  QString title;  ///< what a dialog calls it when it fails from a menu ("Refine"); the name when empty
  /// A rule between arguments the parser cannot express (e.g. TARGET given with its measure): what is
  /// wrong, or an empty string.
  std::function<QString(const CommandArgs&)> check;
  std::function<CommandResult(const CommandArgs&)> run;
  /// Non-empty: the command is known but its capability has not landed; running it answers this.
  QString unavailable;
  /// Whether it may run while an engine job runs (cancel, the view, help). The registry refuses every
  /// other command then (CommandRefusal::Busy); no handler checks the job itself.
  bool whileBusy = false;

  /// `refine [aspect-ratio|min-angle TARGET] [max-cells N]`, made from the params.
  QString syntax() const;
};

}  // namespace harley::ui
