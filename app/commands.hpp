// The sub-commands of gaitopt; each returns the process exit code.
#pragma once

namespace gaitopt::app {

int RunEvaluate(int argc, char** argv);
int RunOptimize(int argc, char** argv);
int RunList(int argc, char** argv);
int RunCompare(int argc, char** argv);
int RunPlot(int argc, char** argv);
int RunReplay(int argc, char** argv);
int RunSweep(int argc, char** argv);
int RunSensitivity(int argc, char** argv);
int RunSummarize(int argc, char** argv);
int RunCalibrate(int argc, char** argv);
int RunView(int argc, char** argv);
int RunReport(int argc, char** argv);
int RunTransfer(int argc, char** argv);
int RunReference(int argc, char** argv);
int RunLandscape(int argc, char** argv);

}  // namespace gaitopt::app
