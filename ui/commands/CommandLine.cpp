#include "commands/CommandLine.h"

#include <algorithm>
#include <cmath>

namespace harley::ui {

namespace {

QString bound(double x) {
  return std::isinf(x) ? (x < 0 ? QStringLiteral("-inf") : QStringLiteral("inf"))
                       : QString::number(x, 'g', 12);
}

QString range(const CommandParam& p) {
  if (std::isinf(p.min) && std::isinf(p.max)) return {};
  if (std::isinf(p.max)) return QStringLiteral(" >= %1").arg(bound(p.min));
  return QStringLiteral(" in [%1, %2]").arg(bound(p.min), bound(p.max));
}

// Checks one word for one parameter; returns what is wrong or an empty string.
QString takeValue(const CommandParam& p, const QString& word, CommandArgs& args) {
  const QString label = p.keyword.isEmpty() ? p.name : p.keyword;
  switch (p.kind) {
    case CommandParam::Kind::Choice:
      if (!p.choices.contains(word))
        return QStringLiteral("%1 takes %2, not '%3'")
            .arg(label, p.choices.join(QStringLiteral(" or ")), word);
      args.set(p.key(), word);
      return {};
    case CommandParam::Kind::Flag:
      args.set(p.key(), true);
      return {};
    case CommandParam::Kind::File:
      if (word.isEmpty()) return QStringLiteral("%1 is empty").arg(label);
      args.set(p.key(), word);
      return {};
    case CommandParam::Kind::Real:
    case CommandParam::Kind::Integer: {
      bool ok = false;
      const double x = word.toDouble(&ok);
      const bool whole = p.kind == CommandParam::Kind::Integer;
      const QString what = whole ? QStringLiteral("a whole number") : QStringLiteral("a number");
      if (!ok || !std::isfinite(x) || (whole && x != std::floor(x)) || x < p.min || x > p.max)
        return QStringLiteral("%1 takes %2%3, not '%4'").arg(label, what, range(p), word);
      if (whole)
        args.set(p.key(), qlonglong(x));
      else
        args.set(p.key(), x);
      return {};
    }
  }
  return {};
}

}  // namespace

QString CommandParam::usage() const {
  if (kind == Kind::Flag) return keyword;
  QString value = kind == Kind::Choice ? choices.join('|') : name;
  if (repeated) value += QStringLiteral(" ...");
  return keyword.isEmpty() ? value : keyword + ' ' + value;
}

QString Command::syntax() const {
  QString s = name;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const CommandParam& p = params[i];
    if (p.joined) continue;  // written with the one before it
    QString part = p.usage();
    for (std::size_t j = i + 1; j < params.size() && params[j].joined; ++j) part += ' ' + params[j].usage();
    s += ' ' + (p.optional ? '[' + part + ']' : part);
  }
  return s;
}

LineWords splitCommandLine(const QString& line) {
  LineWords out;
  qsizetype i = 0;
  const qsizetype n = line.size();
  while (i < n) {
    while (i < n && line[i].isSpace()) ++i;
    if (i >= n || line[i] == '#') break;
    QString word;
    // A word runs to the next space outside quotes; quoted parts may sit inside it ("a b"c is `a bc`).
    while (i < n && !line[i].isSpace()) {
      const QChar c = line[i];
      if (c == '"' || c == '\'') {
        ++i;
        bool closed = false;
        while (i < n) {
          if (line[i] == c) {
            closed = true;
            ++i;
            break;
          }
          if (c == '"' && line[i] == '\\' && i + 1 < n && (line[i + 1] == '"' || line[i + 1] == '\\')) ++i;
          word += line[i++];
        }
        if (!closed) {
          out.error = QStringLiteral("the quote %1 is not closed").arg(c);
          return out;
        }
      } else {
        word += c;
        ++i;
      }
    }
    out.words << word;
  }
  return out;
}

QString parseCommandArguments(const Command& command, const QStringList& givenWords, CommandArgs& args) {
  std::vector<const CommandParam*> positional, keyed;
  QStringList words;
  for (const CommandParam& p : command.params)
    if (p.kind != CommandParam::Kind::Flag) (p.keyword.isEmpty() ? positional : keyed).push_back(&p);
  // Flags stand alone anywhere among the words; the others are read without them.
  for (const QString& w : givenWords) {
    const auto flag = std::find_if(command.params.begin(), command.params.end(), [&w](const CommandParam& p) {
      return p.kind == CommandParam::Kind::Flag && p.keyword == w;
    });
    if (flag == command.params.end()) {
      words << w;
      continue;
    }
    if (args.has(flag->key())) return QStringLiteral("%1 given twice").arg(w);
    (void)takeValue(*flag, w, args);
  }
  const auto keywordParam = [&](const QString& w) -> const CommandParam* {
    for (const CommandParam* p : keyed)
      if (p->keyword == w) return p;
    return nullptr;
  };
  qsizetype k = 0;
  std::size_t given = 0;
  while (k < words.size() && !keywordParam(words[k])) {
    if (given >= positional.size())
      return QStringLiteral("too many arguments ('%1'); usage: %2").arg(words[k], command.syntax());
    const CommandParam& p = *positional[given];
    if (p.repeated) {  // every word up to the first keyword, each checked alone
      QStringList taken;
      for (; k < words.size() && !keywordParam(words[k]); ++k) {
        CommandArgs one;
        if (QString e = takeValue(p, words[k], one); !e.isEmpty()) return e;
        taken << words[k];
      }
      args.set(p.key(), taken);
      ++given;
      break;
    }
    if (QString e = takeValue(p, words[k], args); !e.isEmpty()) return e;
    ++given;
    ++k;
  }
  for (std::size_t j = given; j < positional.size(); ++j) {
    if (!positional[j]->optional)
      return QStringLiteral("%1 missing; usage: %2").arg(positional[j]->name, command.syntax());
    if (positional[j]->joined && j > 0 && j == given)
      return QStringLiteral("%1 missing after %2; usage: %3")
          .arg(positional[j]->name, words[k - 1], command.syntax());
  }
  while (k < words.size()) {
    const CommandParam* p = keywordParam(words[k]);
    if (!p) return QStringLiteral("unexpected '%1'; usage: %2").arg(words[k], command.syntax());
    if (args.has(p->key())) return QStringLiteral("%1 given twice").arg(p->keyword);
    if (k + 1 >= words.size()) return QStringLiteral("%1 needs %2").arg(p->keyword, p->name);
    if (QString e = takeValue(*p, words[k + 1], args); !e.isEmpty()) return e;
    k += 2;
  }
  if (command.check)
    if (QString e = command.check(args); !e.isEmpty()) return e;
  return {};
}

QString quoteCommandWord(const QString& word) {
  bool plain = !word.isEmpty();
  for (const QChar c : word)
    if (c.isSpace() || c == '"' || c == '\'' || c == '#' || c == '\\') plain = false;
  if (plain) return word;
  QString q = QStringLiteral("\"");
  for (const QChar c : word) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + '"';
}

}  // namespace harley::ui
