// app/studio/panels/results_panel.cpp: the results table and its filter, sort and export.
#include "app/studio/panels/results_panel.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <fstream>

#include "app/studio/models/result_table_model.h"

namespace prosodb::studio {

ResultsPanel::ResultsPanel(QWidget* parent)
    : QWidget(parent),
      m_model(new ResultTableModel(this)),
      m_view(new QTableView(this)),
      m_filter(new QLineEdit(this)),
      m_summary(new QLabel(this)) {
    // The model sorts and filters itself (result_table_model.h): a QSortFilterProxyModel would
    // make a QString per cell compared, seconds on a 190,000-row result.
    m_view->setModel(m_model);
    m_view->setSortingEnabled(true);
    m_view->sortByColumn(-1, Qt::AscendingOrder);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->setAlternatingRowColors(true);
    m_view->verticalHeader()->setDefaultSectionSize(m_view->fontMetrics().height() + 6);
    m_view->horizontalHeader()->setStretchLastSection(true);

    m_filter->setPlaceholderText(tr("Filter rows"));
    m_filter->setClearButtonEnabled(true);
    auto* exportButton = new QPushButton(tr("Export CSV…"), this);

    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(0, 0, 0, 0);
    bar->addWidget(m_summary, 1);
    bar->addWidget(m_filter);
    bar->addWidget(exportButton);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 0, 4, 0);
    layout->addLayout(bar);
    layout->addWidget(m_view, 1);

    connect(m_filter, &QLineEdit::textChanged, this, &ResultsPanel::setFilter);
    connect(exportButton, &QPushButton::clicked, this, &ResultsPanel::exportWithDialog);
    connect(m_view, &QTableView::activated, this,
            [this](const QModelIndex& index) { activate(index.row()); });
    connect(m_view, &QTableView::clicked, this,
            [this](const QModelIndex& index) { activate(index.row()); });
    updateSummary();
}

void ResultsPanel::setResults(db::eql::ResultList rows, double elapsedMs, const QString& eql) {
    m_elapsedMs = elapsedMs;
    m_query = eql;
    m_model->setRows(std::move(rows));
    // Widths from the first rows only, so a long result does not stall on measuring.
    m_view->horizontalHeader()->setResizeContentsPrecision(50);
    m_view->resizeColumnsToContents();
    updateSummary();
}

bool ResultsPanel::updateBundle(schema::RowId bundleId, db::eql::ResultList rows) {
    if (!m_model->replaceBundleRows(bundleId, std::move(rows))) return false;
    updateSummary();
    return true;
}

int ResultsPanel::visibleRows() const {
    return m_model->rowCount();
}

const db::eql::ResultRow& ResultsPanel::visibleRow(int row) const {
    return m_model->row(row);
}

void ResultsPanel::setFilter(const QString& text) {
    if (m_filter->text() != text) m_filter->setText(text);
    m_model->setFilter(text);
    updateSummary();
}

void ResultsPanel::sortByColumn(int column, Qt::SortOrder order) {
    m_view->sortByColumn(column, order);
}

void ResultsPanel::activate(int visibleRow) {
    if (visibleRow < 0 || visibleRow >= visibleRows()) return;
    m_view->selectRow(visibleRow);
    emit rowActivated(this->visibleRow(visibleRow));
}

bool ResultsPanel::exportCsv(const QString& file, QString* error) const {
    db::eql::ResultList rows;
    rows.reserve(static_cast<std::size_t>(visibleRows()));
    for (int r = 0; r < visibleRows(); ++r) rows.push_back(visibleRow(r));
    std::ofstream out(file.toStdString(), std::ios::binary);
    if (out) writeResultsCsv(out, rows);
    if (!out) {
        if (error) *error = tr("%1: cannot be written").arg(file);
        return false;
    }
    return true;
}

void ResultsPanel::exportWithDialog() {
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Export results"), QStringLiteral("results.csv"), tr("CSV files (*.csv)"));
    if (file.isEmpty()) return;
    QString error;
    if (!exportCsv(file, &error)) QMessageBox::warning(this, tr("Export failed"), error);
}

void ResultsPanel::updateSummary() {
    const int all = static_cast<int>(m_model->allRows().size());
    QString text = tr("%n row(s)", nullptr, all);
    if (visibleRows() != all) text += tr(", %1 shown").arg(visibleRows());
    if (m_elapsedMs >= 0) text += tr(" in %1 ms").arg(m_elapsedMs, 0, 'f', 1);
    m_summary->setText(text);
}

}  // namespace prosodb::studio
