// app/studio/panels/coverage_chart.cpp: the source choice, the counting and the chart.
#include "app/studio/panels/coverage_chart.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>
#include <fstream>
#include <sstream>

#include "app/analysis/label_coverage.h"
#include "app/charts/comparison_view.h"
#include "app/charts/coverage_figure.h"
#include "app/studio/models/corpus_session.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

QString errorText(const schema::Error& e) {
    return QString::fromStdString(e.where() + ": " + e.message());
}

QString listed(const std::vector<std::string>& items) {
    QStringList out;
    for (const std::string& s : items) out << QString::fromStdString(s);
    return out.isEmpty() ? QObject::tr("none") : out.join(QLatin1Char(' '));
}

}  // namespace

CoverageChart::CoverageChart(QWidget* parent)
    : QWidget(parent, parent ? Qt::Window : Qt::WindowFlags()),
      m_source(new QComboBox),
      m_export(new QPushButton(tr("Export chart…"))),
      m_status(new QLabel),
      m_details(new QLabel),
      m_view(new charts::ComparisonView) {
    setWindowTitle(tr("Phoneme coverage"));
    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Count")));
    top->addWidget(m_source, 1);
    top->addWidget(m_export);
    m_export->setEnabled(false);
    m_details->setWordWrap(true);
    m_details->setTextFormat(Qt::PlainText);
    m_details->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_status->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_status);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_details);
    resize(1400, 620);
    m_source->addItem(tr("a word list file…"), QStringLiteral("file"));
    connect(m_source, &QComboBox::activated, this, &CoverageChart::sourceChosen);
    connect(m_export, &QPushButton::clicked, this, &CoverageChart::chooseExportFile);
    m_status->setText(
        tr("Count a level of the corpus or the words of a word list (CMU dictionary)."));
}

bool CoverageChart::setCorpus(const std::filesystem::path& file) {
    m_corpus = file;
    m_coverage.reset();
    m_view->clear();
    m_details->clear();
    m_export->setEnabled(false);
    m_source->clear();
    m_source->addItem(tr("a word list file…"), QStringLiteral("file"));
    if (file.empty()) return true;
    QStringList names;
    try {
        db::Corpus corpus = db::Corpus::open(file, db::OpenMode::kReadOnly);
        for (const schema::LevelDef& level : corpus.hierarchy().definitions().levels)
            names << QString::fromStdString(level.name);
    } catch (const schema::Error& e) {
        m_corpus.clear();
        m_status->setText(errorText(e));
        return false;
    }
    // Phoneme first: it holds the ARPAbet labels in the thesis's hierarchy.
    if (names.removeAll(QStringLiteral("Phoneme")) > 0) names.prepend(QStringLiteral("Phoneme"));
    for (int i = 0; i < names.size(); ++i)
        m_source->insertItem(i, tr("level %1 of the corpus").arg(names[i]), names[i]);
    m_source->setCurrentIndex(0);
    return true;
}

void CoverageChart::followSession(CorpusSession& session) {
    connect(&session, &CorpusSession::aboutToClose, this, [this] { setCorpus({}); });
    connect(&session, &CorpusSession::opened, this, [this, s = &session] { setCorpus(s->path()); });
}

void CoverageChart::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (!m_coverage && !m_corpus.empty() && !levels().isEmpty()) showLevel(levels().front());
}

QStringList CoverageChart::levels() const {
    QStringList out;
    for (int i = 0; i < m_source->count(); ++i) {
        if (m_source->itemData(i).toString() != QStringLiteral("file"))
            out << m_source->itemData(i).toString();
    }
    return out;
}

bool CoverageChart::showLevel(const QString& level) {
    if (m_corpus.empty()) {
        m_status->setText(tr("No corpus is open."));
        return false;
    }
    try {
        showCoverage(
            analysis::corpusPhonemeCoverage(m_corpus, level.toStdString()),
            tr("%1: level %2").arg(QString::fromStdString(m_corpus.filename().string()), level));
    } catch (const schema::Error& e) {
        m_status->setText(errorText(e));
        return false;
    }
    return true;
}

bool CoverageChart::showWordList(const std::filesystem::path& file,
                                 const std::filesystem::path& dictionary) {
    try {
        std::ifstream in(file, std::ios::binary);
        if (!in)
            throw schema::Error(schema::ErrorKind::kIo, file.string(),
                                "cannot be opened for reading");
        std::ostringstream text;
        text << in.rdbuf();
        const importers::CmuDictionary cmu = analysis::loadCmuDictionary(dictionary);
        showCoverage(analysis::phonemeCoverage(cmu, text.str()),
                     QString::fromStdString(file.filename().string()));
    } catch (const schema::Error& e) {
        m_status->setText(errorText(e));
        return false;
    }
    return true;
}

QString CoverageChart::statusText() const {
    return m_status->text();
}

void CoverageChart::showCoverage(analysis::PhonemeCoverage coverage, const QString& source) {
    m_view->setFigure(
        charts::coverageFigure(coverage, tr("Phoneme coverage: %1").arg(source).toStdString()));
    m_status->setText(tr("%1 tokens, %2 of them phonemes; %3 of 39 phonemes and %4 of 45 "
                         "vowel-stress pairs have none.")
                          .arg(coverage.tokens)
                          .arg(coverage.found)
                          .arg(coverage.missingPhonemes().size())
                          .arg(coverage.missingVowelStress().size()));
    m_details->setText(tr("Not counted (%1): %2")
                           .arg(coverage.outOfDictionary.size())
                           .arg(listed(coverage.outOfDictionary)));
    m_coverage = std::move(coverage);
    m_export->setEnabled(true);
}

void CoverageChart::sourceChosen(int index) {
    const QString choice = m_source->itemData(index).toString();
    if (choice != QStringLiteral("file")) {
        showLevel(choice);
        return;
    }
    const QString file = QFileDialog::getOpenFileName(this, tr("Word list"), QString(),
                                                      tr("Text (*.txt);;All files (*)"));
    if (!file.isEmpty()) showWordList(file.toStdString());
}

void CoverageChart::exportChart(const std::filesystem::path& file,
                                const charts::PlotSize& size) const {
    m_view->exportFigure(file, size);
}

void CoverageChart::chooseExportFile() {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export coverage chart"),
                                                      QStringLiteral("coverage.png"),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (file.isEmpty()) return;
    try {
        exportChart(file.toStdString());
        m_status->setText(tr("Wrote %1").arg(file));
    } catch (const schema::Error& e) {
        QMessageBox::warning(this, tr("Export coverage chart"), errorText(e));
    }
}

}  // namespace prosodb::studio
