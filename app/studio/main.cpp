// bimesh-studio: the desktop application. `bimesh-studio [FILES...]` opens meshes and sessions.
#include "Studio.h"
#include "Translations.h"
#include "ui/MainWindow.h"

#include <bimesh/stage/Stage.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  // --version and --help must work without a display, so answer them before Qt starts a GUI.
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0 || std::strcmp(argv[i], "-v") == 0) {
      std::printf("bimesh-studio %s (stage API %d)\n", BIMESH_VERSION, bimesh::kStageApiVersion);
      return 0;
    }
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("Usage: bimesh-studio [FILES...]\n\n"
                  "Opens surfaces, tet meshes, images, molecules (every format `bimesh formats` lists)\n"
                  "and .bimesh-session files.\n\n"
                  "  -v, --version  print the version and exit\n"
                  "  -h, --help     print this help and exit\n\n"
                  "Stage plugins are searched in $BIMESH_PLUGIN_PATH, then next to the executable.\n");
      return 0;
    }
  }
  // Qt 6.4's RHI renderer for Qt3D crashes without GL and flips captures; the OpenGL one works.
  if (!qEnvironmentVariableIsSet("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");

  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("bimesh"));
  QApplication::setApplicationName(QStringLiteral("bimesh-studio"));
  QApplication::setApplicationDisplayName(QStringLiteral("bimesh studio"));
  QApplication::setApplicationVersion(QStringLiteral(BIMESH_VERSION));

  // The language chosen in View › Language, else the system's (the settings need the names above).
  bimesh::studio::installTranslations(app, bimesh::studio::languageSetting());

  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("files"), QApplication::translate("main", "Meshes or sessions to open"), QStringLiteral("[FILES...]"));
  parser.process(app);

  bimesh::studio::Studio studio;
  bimesh::studio::MainWindow window(studio);
  window.show();
  if (!parser.positionalArguments().isEmpty()) window.openPaths(parser.positionalArguments());
  return app.exec();
}
