#include "parameter_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "discoverage/control/motion_command.hpp"
#include "discoverage/core/geodesic.hpp"
#include "discoverage/explore/registry.hpp"

namespace dc::studio {

namespace {

QString qs(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// Decimals that show a tunable's range and default: integral ranges as integers, tiny ranges
// (cut-offs like 1e-9) with enough digits to tell their values apart.
int decimalsFor(const ParameterSpec& s) {
  const auto integral = [](double v) { return std::floor(v) == v; };
  if (integral(s.default_value) && integral(s.min_value) && integral(s.max_value) &&
      s.max_value >= 16.0)
    return 0;
  if (s.max_value <= 1e-2) return 12;
  return 4;
}

QString tooltip(const QString& doc, const QString& unit, double lo, double hi) {
  return QStringLiteral("%1\n[%2], range %3 .. %4").arg(doc, unit, numberText(lo), numberText(hi));
}

}  // namespace

QString numberText(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return QString::fromLatin1(buf, static_cast<qsizetype>(r.ptr - buf));
}

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);

  auto* strategy_box = new QGroupBox(tr("Strategy"), this);
  auto* strategy_form = new QFormLayout(strategy_box);
  strategy_ = new QComboBox(strategy_box);
  for (const StrategyInfo& s : strategies()) {
    strategy_->addItem(qs(s.name));
    strategy_->setItemData(strategy_->count() - 1, qs(s.citation), Qt::ToolTipRole);
  }
  strategy_form->addRow(tr("name"), strategy_);
  connect(strategy_, &QComboBox::currentTextChanged, this,
          [this](const QString& name) { emit keyChanged(QStringLiteral("strategy"), name); });
  outer->addWidget(strategy_box);

  tunables_ = new QGroupBox(tr("Tunables"), this);
  tunables_form_ = new QFormLayout(tunables_);
  outer->addWidget(tunables_);

  auto* robots = new QGroupBox(tr("Robots and run"), this);
  auto* form = new QFormLayout(robots);
  seed_ = new QSpinBox(robots);
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setKeyboardTracking(false);
  seed_->setToolTip(tr("seed of the random starts and the unicycle noise"));
  form->addRow(tr("seed"), seed_);
  connect(seed_, &QSpinBox::valueChanged, this,
          [this](int v) { emit keyChanged("seed", QString::number(v)); });
  count_ = new QSpinBox(robots);
  count_->setRange(1, 256);
  count_->setKeyboardTracking(false);
  count_->setToolTip(tr("number of robots; changing it draws random starts from the seed"));
  form->addRow(tr("robots"), count_);
  connect(count_, &QSpinBox::valueChanged, this,
          [this](int v) { emit keyChanged("robots.count", QString::number(v)); });
  range_ = addDouble(form, tr("sensing range"), "robots.range", 0.01, 1e4, 3, "m",
                     tr("sensing radius r"));
  speed_ = addDouble(form, tr("speed"), "robots.speed", 0.001, 1e3, 3, "m/iteration",
                     tr("v, travel per iteration"));
  radius_ = addDouble(form, tr("robot radius"), "robots.radius", 0.0, 1e3, 3, "m",
                      tr("body radius; known obstacles are inflated by it"));
  dynamics_ = new QComboBox(robots);
  for (const auto& e : kDynamicsKindNames.entries) dynamics_->addItem(qs(e.second));
  dynamics_->setToolTip(tr("integrator: moves v along the heading; unicycle: turns, then drives"));
  form->addRow(tr("dynamics"), dynamics_);
  connect(dynamics_, &QComboBox::currentTextChanged, this,
          [this](const QString& v) { emit keyChanged("robots.dynamics", v); });
  turn_rate_ = addDouble(form, tr("turn rate"), "robots.unicycle.turn_rate", 1e-6, 10.0, 3,
                         "rad/iteration", tr("unicycle: largest turn per iteration"));
  heading_noise_ =
      addDouble(form, tr("heading noise"), "robots.unicycle.heading_noise", 0.0, 10.0, 4, "rad",
                tr("unicycle: standard deviation of heading noise per iteration (seeded)"));
  position_noise_ =
      addDouble(form, tr("position noise"), "robots.unicycle.position_noise", 0.0, 10.0, 4, "m",
                tr("unicycle: standard deviation of position noise per axis (seeded)"));
  geodesic_ = new QComboBox(robots);
  for (const auto& e : kDistanceModeNames.entries) geodesic_->addItem(qs(e.second));
  geodesic_->setToolTip(tr("geodesic distance: octile (8-neighbour) or any-angle paths"));
  form->addRow(tr("geodesic"), geodesic_);
  connect(geodesic_, &QComboBox::currentTextChanged, this,
          [this](const QString& v) { emit keyChanged("geodesic", v); });
  max_iterations_ = new QSpinBox(robots);
  max_iterations_->setRange(0, std::numeric_limits<int>::max());
  max_iterations_->setSpecialValueText(tr("auto"));
  max_iterations_->setKeyboardTracking(false);
  max_iterations_->setToolTip(
      tr("hard cap on iterations; auto: 50 times the optimum bound's iterations for the map, at least 20000"));
  form->addRow(tr("max iterations"), max_iterations_);
  connect(max_iterations_, &QSpinBox::valueChanged, this,
          [this](int v) { emit keyChanged("limits.max_iterations", QString::number(v)); });
  outer->addWidget(robots);
  outer->addStretch(1);
}

QDoubleSpinBox* ParameterPanel::addDouble(QFormLayout* form, const QString& label, const char* key,
                                          double lo, double hi, int decimals, const QString& unit,
                                          const QString& doc) {
  auto* box = new QDoubleSpinBox(form->parentWidget());
  box->setRange(lo, hi);
  box->setDecimals(decimals);
  box->setSingleStep(std::pow(10.0, -std::min(decimals, 2)));
  box->setSuffix(" " + unit);
  box->setKeyboardTracking(false);
  box->setToolTip(tooltip(doc, unit, lo, hi));
  form->addRow(label, box);
  const QString k = QString::fromLatin1(key);
  connect(box, &QDoubleSpinBox::valueChanged, this,
          [this, k](double v) { emit keyChanged(k, numberText(v)); });
  return box;
}

void ParameterPanel::rebuildStrategyParameters(const io::Scenario& scenario) {
  built_for_ = scenario.config.strategy;
  while (tunables_form_->rowCount() > 0) tunables_form_->removeRow(0);
  const std::optional<StrategyInfo> info = findStrategy(scenario.config.strategy);
  if (!info) return;
  for (const ParameterSpec& spec : info->parameters) {
    double value = spec.default_value;
    for (const auto& [name, v] : scenario.config.strategy_parameters)
      if (name == spec.name) value = v;
    const QString key = QStringLiteral("strategy.") + qs(spec.name);
    const QString tip = tooltip(qs(spec.doc), qs(spec.unit), spec.min_value, spec.max_value);
    if (spec.unit == "bool") {
      auto* box = new QCheckBox(tunables_);
      box->setChecked(value != 0.0);
      box->setToolTip(tip);
      connect(box, &QCheckBox::toggled, this,
              [this, key](bool on) { emit keyChanged(key, on ? "1" : "0"); });
      tunables_form_->addRow(qs(spec.name), box);
      continue;
    }
    auto* box = new QDoubleSpinBox(tunables_);
    box->setDecimals(decimalsFor(spec));
    box->setRange(spec.min_value, spec.max_value);
    box->setValue(value);
    box->setSingleStep(
        decimalsFor(spec) == 0 ? 1.0 : std::max((spec.max_value - spec.min_value) / 100.0, 1e-12));
    box->setSuffix(spec.unit == "-" ? QString() : " " + qs(spec.unit));
    // A spin box shows its special text at its minimum, so only where 0 is that minimum.
    if (!spec.zero_word.empty() && spec.min_value == 0.0) box->setSpecialValueText(qs(spec.zero_word));
    box->setKeyboardTracking(false);
    box->setToolTip(tip);
    connect(box, &QDoubleSpinBox::valueChanged, this,
            [this, key](double v) { emit keyChanged(key, numberText(v)); });
    tunables_form_->addRow(qs(spec.name), box);
  }
}

void ParameterPanel::load(const io::Scenario& scenario, bool rebuild) {
  const SimConfig& c = scenario.config;
  {
    const QSignalBlocker b(strategy_);
    strategy_->setCurrentText(QString::fromStdString(c.strategy));
  }
  if (rebuild || built_for_ != c.strategy) rebuildStrategyParameters(scenario);
  const auto set = [](auto* w, auto value) {
    const QSignalBlocker b(w);
    w->setValue(value);
  };
  set(seed_, static_cast<int>(std::min<std::uint64_t>(
                 c.seed, static_cast<std::uint64_t>(std::numeric_limits<int>::max()))));
  set(count_, c.starts.empty() ? c.robot_count : static_cast<int>(c.starts.size()));
  set(range_, c.sensor_range);
  set(speed_, c.speed);
  set(radius_, c.robot_radius);
  set(turn_rate_, c.unicycle.turn_rate);
  set(heading_noise_, c.unicycle.heading_noise);
  set(position_noise_, c.unicycle.position_noise);
  set(max_iterations_, c.max_iterations);
  {
    const QSignalBlocker b(dynamics_);
    dynamics_->setCurrentText(qs(toString(c.dynamics)));
  }
  {
    const QSignalBlocker b(geodesic_);
    geodesic_->setCurrentText(qs(toString(c.distance_mode)));
  }
}

}  // namespace dc::studio
