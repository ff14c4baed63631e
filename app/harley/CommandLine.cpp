#include "CommandLine.h"

#include <charconv>

namespace harley::cli {

namespace {

bool is(const std::string& arg, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (arg == n) return true;
  return false;
}

}  // namespace

CommandLine parseCommandLine(const std::vector<std::string>& args) {
  CommandLine cl;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    const auto value = [&](const char* what) -> std::string {
      if (k + 1 >= args.size() || args[k + 1].empty())
        throw UsageError("option " + arg + " needs " + what + " after it");
      return args[++k];
    };
    if (is(arg, {"-i", "-I"})) {
      cl.inputPoints = value("an input point file name");
    } else if (is(arg, {"-o", "-O", "-og", "-OG"})) {
      cl.outputGrid = value("an output grid file name");
    } else if (is(arg, {"-ig", "-IG"})) {
      cl.inputGrid = value("an input grid file name");
    } else if (is(arg, {"-is", "-IS"})) {
      cl.inputSolution = value("an input solution file name");
    } else if (is(arg, {"-os", "-OS"})) {
      cl.outputSolution = value("an output solution file name");
      cl.outputSolutionGiven = true;
    } else if (is(arg, {"-minmax", "-MINMAX"})) {
      cl.minmax = true;
    } else if (is(arg, {"-p", "-P", "-partition", "-PARTITION"})) {
      cl.partition = true;
    } else if (is(arg, {"-a", "-A", "-adapt", "-ADAPT"})) {
      cl.adapt = true;
    } else if (is(arg, {"-r", "-R", "-refine", "-REFINE"})) {
      const std::string v = value("a refinement measure number 1..10");
      int ival = 0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), ival);
      if (ec != std::errc() || end != v.data() + v.size() || ival < 1 || ival > 10)
        throw UsageError("option " + arg + " takes a refinement measure number 1..10, not \"" + v + "\"");
      cl.refineMeasure = ival;
    } else if (arg == "--order" || arg.starts_with("--order=")) {
      const std::string v = arg == "--order" ? value("spatial or file") : arg.substr(8);
      if (v == "spatial") cl.order = InsertionOrder::Spatial;
      else if (v == "file") cl.order = InsertionOrder::File;
      else throw UsageError("--order takes spatial or file, not \"" + v + "\"");
    } else if (is(arg, {"-h", "-help", "--help", "-H"})) {
      cl.help = true;
    } else if (arg == "--version") {
      cl.version = true;
    } else {
      throw UsageError("unknown option \"" + arg + "\" (harley --help lists the options)");
    }
  }
  return cl;
}

std::string usageText() {
  return "harley usage:\n"
         "    -i [-I] input point file name                  <default:none>\n"
         "    -o [-O, -og] outfile grid file                 <default:grid.dat>\n"
         "    -ig [-IG] input grid file (-a active)          <default:none>\n"
         "    -is [-IS] input solution file (-a active)      <default:none>\n"
         "    -os [-OS] output solution file (-a active)     <default:soln.new>\n"
         "    -minmax [-MINMAX]                              <default:maxmin>\n"
         "    -p [-partition]                                <default:false>\n"
         "    -a [-adapt] (-ig -is required)                 <default:false>\n"
         "    -r ival [-refine ival]                         <default:ival=6>\n"
         "        ival = 1 -> Velocity Sobolev measure\n"
         "        ival = 2 -> Velocity Divided Difference\n"
         "        ival = 3 -> Pressure Sobolev measure\n"
         "        ival = 4 -> Pressure Divided Difference\n"
         "        ival = 5 -> Density Sobolev measure\n"
         "        ival = 6 -> Density Divided Difference\n"
         "        ival = 7 -> Entropy Sobolev measure\n"
         "        ival = 8 -> Entropy Divided Difference\n"
         "        ival = 9 -> Stag Enthalpy Sobolev measure\n"
         "        ival =10 -> Stag Enthalpy Divided Difference\n"
         "  options of this version:\n"
         "    --order spatial|file   insertion order: Hilbert-sorted rounds (fast) or the file's order\n"
         "                           (as the original HARLEY)                 <default:spatial>\n"
         "    -h, --help             this text\n"
         "    --version              the program's version\n";
}

}  // namespace harley::cli
