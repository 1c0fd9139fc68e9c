// bimesh: the command line host of the bimesh stage plugins.

#include "CliHost.h"

#include <bimesh/core/Error.h>

#include <CLI/CLI.hpp>
#include <QCoreApplication>

#include <csignal>
#include <iostream>
#include <unistd.h>

namespace {

std::atomic<bool>* g_cancel = nullptr;
std::atomic<int> g_interrupts{0};

// First Ctrl+C asks the running stage to stop cleanly; a second one ends the process at once.
void onInterrupt(int) {
  if (++g_interrupts > 1) ::_exit(130);
  if (g_cancel) g_cancel->store(true);
  const char msg[] = "\nbimesh: cancelling (press Ctrl+C again to quit at once)\n";
  [[maybe_unused]] auto n = ::write(STDERR_FILENO, msg, sizeof msg - 1);
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication qtApp(argc, argv);  // for plugin loading; Qt leaves the arguments alone
  QCoreApplication::setApplicationName(QStringLiteral("bimesh"));

  CLI::App app{"bimesh: quality surface and tetrahedral meshes from biomedical data", "bimesh"};
  app.require_subcommand(0, 1);
  bool showVersion = false;
  app.add_flag("--version", showVersion, "Print the version and exit");

  auto* stagesCmd = app.add_subcommand("stages", "List every stage with its parameters, from the loaded plugins");
  bool stagesJson = false;
  stagesCmd->add_flag("--json", stagesJson, "One JSON object");

  auto* pluginsCmd = app.add_subcommand("plugins", "List the plugins found, with load errors");
  bool pluginsJson = false;
  pluginsCmd->add_flag("--json", pluginsJson, "One JSON object");

  auto* formatsCmd = app.add_subcommand("formats", "List the file formats");
  bool formatsJson = false;
  formatsCmd->add_flag("--json", formatsJson, "JSON");

  RunRequest run;
  std::vector<std::string> runWrite;
  auto* runCmd = app.add_subcommand("run", "Run one stage on files");
  runCmd->add_option("stage", run.stage, "Stage id, e.g. surface.remesh")->required();
  runCmd->add_option("-i,--input", run.inputs,
                     "Input file (in the order of the stage's inputs, or role=path); a face selection input takes a "
                     "list of face ids");
  runCmd->add_option("-o,--output", run.outputs, "Output file (in the order of the stage's outputs, or role=path)");
  runCmd->add_option("-p,--param", run.params, "Parameter as key=value (lengths may be N% of the diagonal)");
  runCmd->add_option("--report", run.reportPath, "Write a JSON report: stage, parameters, metrics, timings");
  runCmd->add_option("-W,--write-option", runWrite, "encoding=binary|text, msh_version=2.2|4.1");
  runCmd->add_flag("--json", run.json, "Print the report as JSON on stdout");
  runCmd->add_flag("-q,--quiet", run.quiet, "No progress bar and no summary");

  std::string qualityPath;
  bool qualityJson = false, qualityHist = false;
  auto* qualityCmd = app.add_subcommand("quality", "Measure a mesh: angles, dihedral angles, topology, volume");
  qualityCmd->add_option("mesh", qualityPath, "Mesh file")->required();
  qualityCmd->add_flag("--json", qualityJson, "One JSON object");
  qualityCmd->add_flag("--hist", qualityHist, "Angle histograms");

  std::string convertIn, convertOut;
  std::vector<std::string> convertWrite;
  bool convertQuiet = false;
  auto* convertCmd = app.add_subcommand("convert", "Convert a mesh file to another format");
  convertCmd->add_option("input", convertIn, "Input file")->required();
  convertCmd->add_option("output", convertOut, "Output file; its extension picks the format")->required();
  convertCmd->add_option("-W,--write-option", convertWrite, "encoding=binary|text, msh_version=2.2|4.1");
  convertCmd->add_flag("-q,--quiet", convertQuiet, "No summary");

  std::string pipelinePath, pipelineReport;
  bool pipelineQuiet = false;
  auto* pipelineCmd = app.add_subcommand("pipeline", "Run a recorded list of stages (STEPS.json)");
  pipelineCmd->add_option("steps", pipelinePath, "Pipeline file")->required();
  pipelineCmd->add_option("--report", pipelineReport, "Write a JSON report of every step");
  pipelineCmd->add_flag("-q,--quiet", pipelineQuiet, "No progress");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "bimesh: " << e.what() << "\nRun 'bimesh --help' for usage.\n";
    return 2;
  }

  CliHost host;
  g_cancel = &host.sink().cancelFlag();
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  try {
    if (showVersion) return host.version();
    if (*stagesCmd) return host.listStages(stagesJson);
    if (*pluginsCmd) return host.listPlugins(pluginsJson);
    if (*formatsCmd) return host.listFormats(formatsJson);
    if (*runCmd) {
      run.writeOptions = parseWriteOptions(runWrite);
      return host.run(run);
    }
    if (*qualityCmd) return host.quality(qualityPath, qualityJson, qualityHist);
    if (*convertCmd) return host.convert(convertIn, convertOut, parseWriteOptions(convertWrite), convertQuiet);
    if (*pipelineCmd) return host.pipeline(pipelinePath, pipelineReport, pipelineQuiet);
  } catch (const bimesh::Error& e) {
    std::cerr << "bimesh: " << e.what() << "\n";
    return bimesh::exitCodeFor(e.kind());
  }
  std::cout << app.help();
  return 2;
}
