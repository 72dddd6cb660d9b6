// app/studio/dialogs/fit_dialog.cpp: the take list and the align and fit forms.
#include "app/studio/dialogs/fit_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <map>

#include "db/corpus.h"
#include "db/rig_store.h"
#include "db/session_store.h"
#include "db/take_store.h"

namespace prosodb::studio {

namespace {

constexpr int kTakeIdRole = Qt::UserRole;

QStringList splitList(const QString& text) {
    QStringList out;
    for (const QString& w : text.split(u',', Qt::SkipEmptyParts))
        if (!w.trimmed().isEmpty()) out << w.trimmed();
    return out;
}

QSpinBox* frameBox(int minimum, const QString& special) {
    auto* box = new QSpinBox;
    box->setRange(minimum, 100000000);
    box->setSpecialValueText(special);
    return box;
}

QDoubleSpinBox* numberBox(double maximum, int decimals, const QString& suffix) {
    auto* box = new QDoubleSpinBox;
    box->setRange(0, maximum);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    return box;
}

}  // namespace

FitDialog::FitDialog(db::Corpus& corpus, bool align, bool fit, QWidget* parent)
    : QDialog(parent),
      m_takes(new QListWidget),
      m_align(new QGroupBox(tr("Head-align first (prosodb align)"))),
      m_reference(new QLineEdit),
      m_neutralEnd(frameBox(-1, tr("whole take"))),
      m_fillGaps(frameBox(0, tr("none"))),
      m_lowpass(numberBox(1000, 2, tr(" Hz"))),
      m_fit(new QGroupBox(tr("Fit the rig (prosodb fit)"))),
      m_rig(new QComboBox),
      m_method(new QComboBox),
      m_smooth(numberBox(1e6, 3, QString())),
      m_huber(numberBox(1000, 2, tr(" mm"))),
      m_calibrate(new QCheckBox(tr("Calibrate the rig on the neutral frames first"))),
      m_calibrateEnd(frameBox(-1, tr("whole take"))),
      m_landmarks(new QLineEdit),
      m_scale(new QCheckBox(tr("Calibration fits a scale too"))),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setWindowTitle(fit ? tr("Fit takes") : tr("Align takes"));
    std::map<schema::RowId, std::string> bundles;
    for (const schema::Bundle& b : corpus.sessions().bundles())
        bundles[b.id] = b.sessionName + "/" + b.name;
    for (const db::TakeSummary& t : corpus.takes().list()) {
        auto* item = new QListWidgetItem(
            tr("take %1: %2 (%3, %4 frames%5)")
                .arg(t.id)
                .arg(QString::fromStdString(t.name), QString::fromStdString(bundles[t.bundleId]))
                .arg(t.frames)
                .arg(t.derivation.empty() ? QString()
                                          : ", " + QString::fromStdString(t.derivation)));
        item->setData(kTakeIdRole, QVariant::fromValue<qlonglong>(t.id));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
        // Aligning starts from raw takes; fitting alone from the aligned ones.
        item->setCheckState(t.derivation.empty() == align ? Qt::Checked : Qt::Unchecked);
        m_takes->addItem(item);
    }
    m_reference->setPlaceholderText(tr("the thesis jig (jig1:LOH …)"));
    auto* alignForm = new QFormLayout(m_align);
    alignForm->addRow(tr("Reference markers"), m_reference);
    alignForm->addRow(tr("Neutral stretch ends at frame"), m_neutralEnd);
    alignForm->addRow(tr("Fill gaps up to"), m_fillGaps);
    alignForm->addRow(tr("Low-pass cut-off"), m_lowpass);
    m_lowpass->setSpecialValueText(tr("none"));
    m_align->setCheckable(true);
    m_align->setChecked(align);

    m_rig->setEditable(true);
    m_rig->addItem(QStringLiteral("default"));
    for (const schema::Rig& r : corpus.rigs().list())
        if (r.name != "default") m_rig->addItem(QString::fromStdString(r.name));
    m_method->addItems({QStringLiteral("lm"), QStringLiteral("grid")});
    m_landmarks->setPlaceholderText(tr("ROLE=MARKER, comma-separated (nose_tip=…, upper_lip=…)"));
    auto* fitForm = new QFormLayout(m_fit);
    fitForm->addRow(tr("Rig"), m_rig);
    fitForm->addRow(tr("Method"), m_method);
    fitForm->addRow(tr("Smoothness (lm)"), m_smooth);
    fitForm->addRow(tr("Huber threshold (lm)"), m_huber);
    m_huber->setSpecialValueText(tr("least squares"));
    fitForm->addRow(QString(), m_calibrate);
    fitForm->addRow(tr("Neutral frames: 0 to"), m_calibrateEnd);
    fitForm->addRow(tr("Landmarks"), m_landmarks);
    fitForm->addRow(QString(), m_scale);
    m_fit->setCheckable(true);
    m_fit->setChecked(fit);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_takes, 1);
    layout->addWidget(m_align);
    layout->addWidget(m_fit);
    layout->addWidget(m_buttons);
    update();
    connect(m_takes, &QListWidget::itemChanged, this, &FitDialog::update);
    connect(m_align, &QGroupBox::toggled, this, &FitDialog::update);
    connect(m_fit, &QGroupBox::toggled, this, &FitDialog::update);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    resize(620, 640);
}

FitRequest FitDialog::request() const {
    FitRequest r;
    for (int i = 0; i < m_takes->count(); ++i) {
        const QListWidgetItem* item = m_takes->item(i);
        if (item->checkState() == Qt::Checked)
            r.takes.push_back(item->data(kTakeIdRole).toLongLong());
    }
    r.align = m_align->isChecked();
    for (const QString& m : splitList(m_reference->text()))
        r.alignOptions.reference.push_back(m.toStdString());
    r.alignOptions.neutralEnd = m_neutralEnd->value();
    r.alignOptions.fillGaps = m_fillGaps->value();
    r.alignOptions.lowpassHz = m_lowpass->value();
    r.fit = m_fit->isChecked();
    r.rig = m_rig->currentText().trimmed().toStdString();
    r.fitOptions.method = m_method->currentText().toStdString();
    r.fitOptions.smooth = m_smooth->value();
    r.fitOptions.huberMm = m_huber->value();
    r.fitOptions.calibrate = m_calibrate->isChecked();
    r.fitOptions.calibrateEnd = m_calibrateEnd->value();
    for (const QString& l : splitList(m_landmarks->text())) {
        r.fitOptions.landmarks.emplace_back(l.section(u'=', 0, 0).trimmed().toStdString(),
                                            l.section(u'=', 1).trimmed().toStdString());
    }
    r.fitOptions.scale = m_scale->isChecked();
    return r;
}

void FitDialog::setRequest(const FitRequest& r) {
    for (int i = 0; i < m_takes->count(); ++i) {
        QListWidgetItem* item = m_takes->item(i);
        const schema::RowId id = item->data(kTakeIdRole).toLongLong();
        item->setCheckState(std::find(r.takes.begin(), r.takes.end(), id) != r.takes.end()
                                ? Qt::Checked
                                : Qt::Unchecked);
    }
    m_align->setChecked(r.align);
    QStringList reference;
    for (const std::string& m : r.alignOptions.reference) reference << QString::fromStdString(m);
    m_reference->setText(reference.join(QStringLiteral(", ")));
    m_neutralEnd->setValue(static_cast<int>(r.alignOptions.neutralEnd));
    m_fillGaps->setValue(r.alignOptions.fillGaps);
    m_lowpass->setValue(r.alignOptions.lowpassHz);
    m_fit->setChecked(r.fit);
    m_rig->setCurrentText(QString::fromStdString(r.rig));
    m_method->setCurrentText(QString::fromStdString(r.fitOptions.method));
    m_smooth->setValue(r.fitOptions.smooth);
    m_huber->setValue(r.fitOptions.huberMm);
    m_calibrate->setChecked(r.fitOptions.calibrate);
    m_calibrateEnd->setValue(static_cast<int>(r.fitOptions.calibrateEnd));
    QStringList landmarks;
    for (const auto& [role, marker] : r.fitOptions.landmarks)
        landmarks << QString::fromStdString(role + "=" + marker);
    m_landmarks->setText(landmarks.join(QStringLiteral(", ")));
    m_scale->setChecked(r.fitOptions.scale);
    update();
}

int FitDialog::takeCount() const {
    return m_takes->count();
}

bool FitDialog::acceptable() const {
    const FitRequest r = request();
    return !r.takes.empty() && (r.align || r.fit);
}

void FitDialog::update() {
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(acceptable());
}

}  // namespace prosodb::studio
