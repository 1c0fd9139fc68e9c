// Runs the studio's Qt tests: all of them, or those named first on the command line
// ("document", "undo"...); further arguments go to QTest.
#include "StudioTestSupport.h"

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>

#include <cstring>
#include <iostream>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("bimesh-tests"));
  QStandardPaths::setTestModeEnabled(true);
  QSettings().clear();  // test settings persist between runs; every run starts fresh
  auto& tests = bimesh::studio::support::testRegistry();
  std::vector<std::string> chosen;
  int first = 1;
  while (first < argc && argv[first][0] != '-') chosen.push_back(argv[first++]);
  if (chosen.empty())
    for (const auto& [name, f] : tests) chosen.push_back(name);
  std::vector<char*> rest{argv[0]};
  for (int i = first; i < argc; ++i) rest.push_back(argv[i]);
  int failures = 0;
  for (const std::string& name : chosen) {
    auto it = tests.find(name);
    if (it == tests.end()) {
      std::cerr << "no test named " << name << "\n";
      return 2;
    }
    std::unique_ptr<QObject> test(it->second());
    failures += QTest::qExec(test.get(), int(rest.size()), rest.data());
  }
  return failures == 0 ? 0 : 1;
}
