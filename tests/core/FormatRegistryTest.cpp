// The registry template behind the mesh and solution formats (core/pipeline/FormatRegistry.h), on a format
// type of the test's own: the fallback for a name no extension selects, the extension matched whatever the
// case of either side, a bare dotted extension naming no file while an undotted one may be the whole name,
// the latest added format taking an extension over, the order formats() lists, a doubled extension
// (".tar.gz") matched as the end of the name like any other, and a lookup on a second list of extensions.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "pipeline/FormatRegistry.h"

namespace harley {
namespace {

class StubFormat {
 public:
  StubFormat(std::string name, std::vector<std::string> extensions, std::vector<std::string> written = {})
      : name_(std::move(name)), extensions_(std::move(extensions)), written_(std::move(written)) {}
  virtual ~StubFormat() = default;
  const std::string& name() const { return name_; }
  virtual std::vector<std::string> extensions() const { return extensions_; }
  virtual std::vector<std::string> writtenExtensions() const { return written_; }

 private:
  std::string name_;
  std::vector<std::string> extensions_;
  std::vector<std::string> written_;
};

using Registry = pipeline::FormatRegistry<StubFormat>;

std::shared_ptr<const StubFormat> stub(std::string name, std::vector<std::string> extensions,
                                       std::vector<std::string> written = {}) {
  return std::make_shared<const StubFormat>(std::move(name), std::move(extensions), std::move(written));
}

// The names of `formats` in order, for one comparison of the whole listing.
std::vector<std::string> namesOf(const std::vector<const StubFormat*>& formats) {
  std::vector<std::string> names;
  for (const StubFormat* f : formats) names.push_back(f->name());
  return names;
}

TEST(FormatRegistry, ANameNoExtensionSelectsGoesToTheFallback) {
  Registry r;
  EXPECT_EQ(r.fallback(), nullptr);
  EXPECT_EQ(r.byExtensionOrFallback("out"), nullptr);  // neither: the caller says what that means
  r.add(stub("table", {".csv"}));
  EXPECT_EQ(r.byExtensionOrFallback("out"), nullptr);
  const auto plain = stub("plain", {".txt"});
  r.add(plain, true);
  EXPECT_EQ(r.fallback(), plain.get());
  EXPECT_EQ(r.byExtension("out"), nullptr);
  EXPECT_EQ(r.byExtensionOrFallback("out"), plain.get());             // no extension at all
  EXPECT_EQ(r.byExtensionOrFallback("channel.grid.2"), plain.get());  // an extension nobody takes
  EXPECT_EQ(r.byExtensionOrFallback("dir.csv/out"), plain.get());     // a dot in a folder's name
  EXPECT_EQ(r.byExtensionOrFallback("a.csv")->name(), "table");
  // A later fallback replaces the earlier one; the earlier stays a format with its extension.
  const auto other = stub("other", {".dat"});
  r.add(other, true);
  EXPECT_EQ(r.byExtensionOrFallback("out"), other.get());
  EXPECT_EQ(r.byExtensionOrFallback("a.txt"), plain.get());
}

TEST(FormatRegistry, TheExtensionMatchesWhateverTheCaseOfEitherSide) {
  Registry r;
  const auto vtu = stub("vtu", {".vtu"});
  const auto shout = stub("shout", {".CGNS"});
  r.add(vtu);
  r.add(shout);
  EXPECT_EQ(r.byExtension("a.vtu"), vtu.get());
  EXPECT_EQ(r.byExtension("A.VTU"), vtu.get());
  EXPECT_EQ(r.byExtension("Case.Vtu"), vtu.get());
  EXPECT_EQ(r.byExtension("a.cgns"), shout.get());
  EXPECT_EQ(r.byExtension("a.CgNs"), shout.get());
  EXPECT_EQ(r.withExtension(".VTU"), vtu.get());
  EXPECT_EQ(r.withExtension(".cgns"), shout.get());
  // withExtension takes the extension exactly as registered (but its case), never a path or no dot.
  EXPECT_EQ(r.withExtension("vtu"), nullptr);
  EXPECT_EQ(r.withExtension("a.vtu"), nullptr);
  EXPECT_EQ(r.byExtension("a.vtux"), nullptr);
}

TEST(FormatRegistry, ABareDottedExtensionNamesNoFileButAnUndottedOneMayBeTheWholeName) {
  Registry r;
  const auto vtu = stub("vtu", {".vtu"});
  const auto foam = stub("foam", {"constant/polyMesh"});
  r.add(vtu);
  r.add(foam);
  EXPECT_EQ(r.byExtension(".vtu"), nullptr);
  EXPECT_EQ(r.byExtension("x.vtu"), vtu.get());  // one character before the dot is a name
  EXPECT_EQ(r.byExtension("constant/polyMesh"), foam.get());
  EXPECT_EQ(r.byExtension("run/constant/polymesh"), foam.get());
  EXPECT_EQ(r.byExtension("polyMesh"), nullptr);
  EXPECT_FALSE(pipeline::endsInExtension("anything", ""));  // an empty extension selects nothing
  EXPECT_TRUE(pipeline::endsInExtension("a.vtu", ".VTU"));
  EXPECT_FALSE(pipeline::endsInExtension(".vtu", ".vtu"));
}

TEST(FormatRegistry, TheLatestAddedFormatTakesAnExtensionOverAndFormatsListsTheOrderAdded) {
  Registry r;
  const auto grid = stub("grid", {".grid", ".dat"});
  r.add(grid, true);
  r.add(stub("csv", {".csv"}));
  const auto newer = stub("newer grid", {".GRID"});
  r.add(newer);
  EXPECT_EQ(r.byExtension("a.grid"), newer.get());
  EXPECT_EQ(r.withExtension(".grid"), newer.get());
  EXPECT_EQ(r.byExtension("a.dat"), grid.get());  // its other extension is still the first's
  EXPECT_EQ(r.fallback(), grid.get());            // and it stays the fallback
  EXPECT_EQ(namesOf(r.formats()), (std::vector<std::string>{"grid", "csv", "newer grid"}));
  // What the registry handed out stays valid while it grows (it holds the formats, not their places).
  const StubFormat* held = r.byExtension("a.csv");
  for (int k = 0; k < 100; ++k) r.add(stub("more " + std::to_string(k), {".m" + std::to_string(k)}));
  EXPECT_EQ(r.byExtension("b.csv"), held);
  EXPECT_EQ(held->name(), "csv");
  EXPECT_EQ(r.formats().size(), 103u);
  EXPECT_EQ(r.formats().front(), grid.get());
  EXPECT_EQ(r.formats().back()->name(), "more 99");
}

TEST(FormatRegistry, ADoubledExtensionIsTheEndOfTheNameLikeAnyOther) {
  Registry r;
  const auto tarGz = stub("tarball", {".tar.gz"});
  const auto tar = stub("tar", {".tar"});
  r.add(tarGz);
  r.add(tar);
  EXPECT_EQ(r.byExtension("mesh.tar.gz"), tarGz.get());
  EXPECT_EQ(r.byExtension("MESH.TAR.GZ"), tarGz.get());
  EXPECT_EQ(r.byExtension("mesh.tar"), tar.get());
  EXPECT_EQ(r.byExtension(".tar.gz"), nullptr);
  EXPECT_EQ(r.byExtension("mesh.gz"), nullptr);
  EXPECT_EQ(r.withExtension(".tar.gz"), tarGz.get());
  // Not the longest match: the latest added format whose extension ends the name, as for any extension.
  const auto gz = stub("gzip", {".gz"});
  r.add(gz);
  EXPECT_EQ(r.byExtension("mesh.tar.gz"), gz.get());
}

TEST(FormatRegistry, ALookupReadsTheListItIsGiven) {
  Registry r;
  const auto plain = stub("plain", {});
  const auto vtk = stub("vtk", {".vtu", ".vtk"}, {".vtu"});
  r.add(plain, true);
  r.add(vtk);
  EXPECT_EQ(r.byExtension("a.vtk"), vtk.get());
  EXPECT_EQ(r.byExtension("a.vtk", &StubFormat::writtenExtensions), nullptr);
  EXPECT_EQ(r.byExtensionOrFallback("a.vtk", &StubFormat::writtenExtensions), plain.get());
  EXPECT_EQ(r.byExtensionOrFallback("a.VTU", &StubFormat::writtenExtensions), vtk.get());
  EXPECT_EQ(r.withExtension(".vtk", &StubFormat::writtenExtensions), nullptr);
  EXPECT_EQ(r.withExtension(".vtu", &StubFormat::writtenExtensions), vtk.get());
}

}  // namespace
}  // namespace harley
