#pragma once
// User-visible texts of stages. Plugins mark them with QT_TRANSLATE_NOOP(stage id, ...) (or with the
// StageInfo::translationContext that several stages share), so they are translated here in that context.

#include <bimesh/stage/Metrics.h>
#include <bimesh/stage/Stage.h>

#include <QString>

namespace bimesh::studio {

// The context the stage's texts are translated in: its translationContext, else its id.
const std::string& stageTranslationContext(const StageInfo& info);
QString stageText(const StageInfo& info, const std::string& text);
QString stageTitle(const StageInfo& info);
QString stageCategory(const StageInfo& info);
// "0.5", "1.5% of the diagonal", "true"...
QString describeValue(const ParamValue& value);
// A metric value for the log: numbers with 6 significant digits, vectors as their size.
QString describeMetric(const MetricValue& value);

}  // namespace bimesh::studio
