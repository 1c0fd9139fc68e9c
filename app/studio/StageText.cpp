#include "StageText.h"

#include <QCoreApplication>

namespace bimesh::studio {

const std::string& stageTranslationContext(const StageInfo& info) {
  return info.translationContext.empty() ? info.id : info.translationContext;
}

QString stageText(const StageInfo& info, const std::string& text) {
  if (text.empty()) return {};
  return QCoreApplication::translate(stageTranslationContext(info).c_str(), text.c_str());
}

QString stageTitle(const StageInfo& info) {
  return info.title.empty() ? QString::fromStdString(info.id) : stageText(info, info.title);
}

QString stageCategory(const StageInfo& info) {
  return info.category.empty() ? QCoreApplication::translate("bimesh::studio", "Other") : stageText(info, info.category);
}

QString describeValue(const ParamValue& value) { return QString::fromStdString(formatParamValue(value)); }

QString describeMetric(const MetricValue& value) {
  return std::visit(
      [](const auto& v) -> QString {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) return v ? QStringLiteral("yes") : QStringLiteral("no");
        else if constexpr (std::is_same_v<T, std::int64_t>) return QString::number(v);
        else if constexpr (std::is_same_v<T, double>) return QString::number(v, 'g', 6);
        else if constexpr (std::is_same_v<T, std::string>) return QString::fromStdString(v);
        else return QCoreApplication::translate("bimesh::studio", "[%n values]", nullptr, int(v.size()));
      },
      value);
}

}  // namespace bimesh::studio
