#pragma once
/// \file FormatRegistry.h
/// The one registry mechanism behind the mesh formats (MeshFormats.h) and the solution formats
/// (SolutionFormats.h): formats kept in the order added, one of them the fallback for a name no extension
/// selects, and a format found by the end of a path whatever its case, the latest added winning, so that a
/// later layer (VTK's) takes an extension over. `Format` is any class with
/// `std::vector<std::string> extensions() const`; a registry may also match on another list of the same
/// shape (the solution formats' `writtenExtensions`).

#include <memory>
#include <string>
#include <vector>

namespace harley::pipeline {

/// `name` with its ASCII letters in lower case, as paths and extensions are compared.
std::string lowerCaseName(std::string name);

/// Whether `lowerPath` (already lower case) ends in `extension` (any case). An extension with a leading dot
/// needs a name before it (".vtu" alone names no file); one without ("constant/polyMesh") may be the whole
/// path. An empty extension selects nothing.
bool endsInExtension(const std::string& lowerPath, const std::string& extension);

template <class Format>
class FormatRegistry {
 public:
  /// Which of a format's lists of extensions a lookup reads.
  using ExtensionList = std::vector<std::string> (Format::*)() const;

  /// Adds a format; a later one with an extension already taken takes it over. The `fallback` format is
  /// the one for a name no extension selects (a later fallback replaces an earlier one).
  void add(std::shared_ptr<const Format> format, bool fallback = false) {
    if (fallback) fallback_ = format;
    formats_.push_back(std::move(format));
  }

  /// The latest added format one of whose extensions (in `list`) ends `path`, or null.
  const Format* byExtension(const std::string& path, ExtensionList list = &Format::extensions) const {
    const std::string name = lowerCaseName(path);
    return latestWhere(list, [&](const std::string& e) { return endsInExtension(name, e); });
  }

  /// The latest added format that has exactly `extension` (".vtu", any case) in `list`, or null.
  const Format* withExtension(const std::string& extension, ExtensionList list = &Format::extensions) const {
    const std::string wanted = lowerCaseName(extension);
    return latestWhere(list, [&](const std::string& e) { return lowerCaseName(e) == wanted; });
  }

  /// The format for `path`: by extension, else the fallback; null when there is neither.
  const Format* byExtensionOrFallback(const std::string& path,
                                      ExtensionList list = &Format::extensions) const {
    if (const Format* f = byExtension(path, list)) return f;
    return fallback_.get();
  }

  /// The fallback format, or null.
  const Format* fallback() const { return fallback_.get(); }

  /// Every format, in the order added.
  std::vector<const Format*> formats() const {
    std::vector<const Format*> out;
    out.reserve(formats_.size());
    for (const auto& f : formats_) out.push_back(f.get());
    return out;
  }

 private:
  // The latest added format with an extension in `list` that `matches`: the later layer wins.
  template <class Matches>
  const Format* latestWhere(ExtensionList list, const Matches& matches) const {
    for (auto it = formats_.rbegin(); it != formats_.rend(); ++it)
      for (const std::string& e : ((**it).*list)())
        if (matches(e)) return it->get();
    return nullptr;
  }

  std::vector<std::shared_ptr<const Format>> formats_;
  std::shared_ptr<const Format> fallback_;
};

}  // namespace harley::pipeline
