// app/studio/dialogs/segment_dialog.cpp: the segmentation form.
#include "app/studio/dialogs/segment_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

namespace prosodb::studio {

SegmentDialog::SegmentDialog(QWidget* parent)
    : QDialog(parent),
      m_prompts(new QLineEdit),
      m_aligner(new QComboBox),
      m_lexicon(new QLineEdit),
      m_bundles(new QLineEdit),
      m_replace(new QCheckBox(tr("Replace bundles that already have segments"))),
      m_force(new QCheckBox(tr("Also replace bundles with hand edits (force)"))),
      m_jobs(new QSpinBox),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setWindowTitle(tr("Segment recordings from their prompts"));
    m_prompts->setPlaceholderText(tr("bundle<TAB>text lines, or a folder of BUNDLE.txt files"));
    // Item data: the aligner's CLI name, so that the order of the list does not matter.
    m_aligner->addItem(tr("HMM (CMU Sphinx US English model)"), QStringLiteral("hmm"));
    m_aligner->addItem(tr("DTW against Festival's rendering"), QStringLiteral("dtw"));
    m_lexicon->setPlaceholderText(tr("none (else a CMU-format lexicon, taking precedence)"));
    m_bundles->setPlaceholderText(tr("every prompted bundle (else a regular expression)"));
    m_jobs->setRange(1, std::max(1, QThread::idealThreadCount()));
    auto* file = new QPushButton(tr("File…"));
    auto* folder = new QPushButton(tr("Folder…"));
    auto* promptsRow = new QHBoxLayout;
    promptsRow->addWidget(m_prompts, 1);
    promptsRow->addWidget(file);
    promptsRow->addWidget(folder);
    auto* lexicon = new QPushButton(tr("Browse…"));
    auto* lexiconRow = new QHBoxLayout;
    lexiconRow->addWidget(m_lexicon, 1);
    lexiconRow->addWidget(lexicon);
    auto* form = new QFormLayout;
    form->addRow(tr("Prompts"), promptsRow);
    form->addRow(tr("Aligner"), m_aligner);
    form->addRow(tr("Lexicon"), lexiconRow);
    form->addRow(tr("Bundles"), m_bundles);
    form->addRow(QString(), m_replace);
    form->addRow(QString(), m_force);
    form->addRow(tr("Bundles at once"), m_jobs);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_buttons);
    setRequest(SegmentRequest{});
    connect(file, &QPushButton::clicked, this, [this] { browsePrompts(false); });
    connect(folder, &QPushButton::clicked, this, [this] { browsePrompts(true); });
    connect(lexicon, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Lexicon (CMU format)"));
        if (!f.isEmpty()) m_lexicon->setText(f);
    });
    connect(m_prompts, &QLineEdit::textChanged, this, &SegmentDialog::update);
    connect(m_replace, &QCheckBox::toggled, this, &SegmentDialog::update);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

SegmentRequest SegmentDialog::request() const {
    SegmentRequest r;
    r.prompts = m_prompts->text().trimmed().toStdString();
    r.aligner = pipeline::alignerFromName(m_aligner->currentData().toString().toStdString())
                    .value_or(pipeline::AlignerKind::kHmm);
    r.lexicon = m_lexicon->text().trimmed().toStdString();
    r.bundlePattern = m_bundles->text().trimmed().toStdString();
    r.replace = m_replace->isChecked();
    r.force = r.replace && m_force->isChecked();
    r.jobs = m_jobs->value();
    return r;
}

void SegmentDialog::setRequest(const SegmentRequest& r) {
    m_prompts->setText(QString::fromStdString(r.prompts.string()));
    m_aligner->setCurrentIndex(
        m_aligner->findData(QLatin1String(pipeline::alignerName(r.aligner))));
    m_lexicon->setText(QString::fromStdString(r.lexicon.string()));
    m_bundles->setText(QString::fromStdString(r.bundlePattern));
    m_replace->setChecked(r.replace);
    m_force->setChecked(r.replace && r.force);
    m_jobs->setValue(r.jobs);
    update();
}

bool SegmentDialog::acceptable() const {
    return !m_prompts->text().trimmed().isEmpty();
}

void SegmentDialog::browsePrompts(bool folder) {
    const QString path =
        folder ? QFileDialog::getExistingDirectory(this, tr("Folder of BUNDLE.txt files"))
               : QFileDialog::getOpenFileName(this, tr("Prompt list"), QString(),
                                              tr("Prompt lists (*.tsv *.txt);;All files (*)"));
    if (!path.isEmpty()) m_prompts->setText(path);
}

void SegmentDialog::update() {
    m_force->setEnabled(m_replace->isChecked());
    if (!m_replace->isChecked()) m_force->setChecked(false);
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(acceptable());
}

}  // namespace prosodb::studio
