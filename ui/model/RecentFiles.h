#pragma once
/// \file RecentFiles.h
/// The File > Open recent list: each file once, by its canonical path (a file opened as a relative path,
/// through "..", or through a symbolic link is the same entry), newest first; and how an entry is named in
/// the menu: the file's name followed by its folder, so two files of the same name in different folders
/// are told apart (the menu entry's tooltip is the whole path).

#include <QString>
#include <QStringList>

namespace harley::ui {

/// The path as the list keeps it: the canonical path of an existing file, else the absolute one.
QString recentFileKey(const QString& path);
/// `files` with `path` first, every file once (by recentFileKey), at most `max` entries.
QStringList withRecentFile(const QStringList& files, const QString& path, int max);
/// `files` with duplicates (by recentFileKey) dropped, the first of each kept.
QStringList distinctRecentFiles(const QStringList& files);
/// "channel.grid — ~/meshes/case4": the name, then the folder (the home folder written ~).
QString recentFileLabel(const QString& path);

}  // namespace harley::ui
