#pragma once
// The settings of a run as widgets: the strategy chooser with every tunable of the strategy
// registry (its range, unit and doc as limits and tooltip), and the scenario's seed, robots,
// sensing range, speed, radius, dynamics and noise, geodesic mode and iteration limit. Every change
// is reported as a scenario key and YAML value (io::setScenarioKey's names), which the main window
// applies to the document; load() shows the document's values again (also after a rejected value).

#include <QString>
#include <QWidget>
#include <string>

#include "discoverage/io/scenario.hpp"

class QComboBox;
class QFormLayout;
class QGroupBox;
class QDoubleSpinBox;
class QSpinBox;

namespace dc::studio {

class ParameterPanel final : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);
  /// Shows the values of `scenario` (no signals are emitted). The tunables' widgets are rebuilt
  /// when the strategy changed or `rebuild` is set; never do that from one of their own signals
  /// (it deletes them), queue it instead.
  void load(const io::Scenario& scenario, bool rebuild = false);

 signals:
  void keyChanged(const QString& key, const QString& value);

 private:
  void rebuildStrategyParameters(const io::Scenario& scenario);
  QDoubleSpinBox* addDouble(QFormLayout* form, const QString& label, const char* key, double lo,
                            double hi, int decimals, const QString& unit, const QString& doc);

  std::string built_for_;  // the strategy whose tunables are shown
  QComboBox* strategy_ = nullptr;
  QGroupBox* tunables_ = nullptr;
  QFormLayout* tunables_form_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QSpinBox* count_ = nullptr;
  QDoubleSpinBox* range_ = nullptr;
  QDoubleSpinBox* speed_ = nullptr;
  QDoubleSpinBox* radius_ = nullptr;
  QComboBox* dynamics_ = nullptr;
  QDoubleSpinBox* turn_rate_ = nullptr;
  QDoubleSpinBox* heading_noise_ = nullptr;
  QDoubleSpinBox* position_noise_ = nullptr;
  QComboBox* geodesic_ = nullptr;
  QSpinBox* max_iterations_ = nullptr;
};

/// Shortest text of a double that reads back to the same value (as scenario files write numbers).
QString numberText(double value);

}  // namespace dc::studio
