// app/studio/panels/bundle_notes_panel.cpp: annotator, status and comments of the open bundle.
#include "app/studio/panels/bundle_notes_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <set>
#include <vector>

#include "app/studio/models/corpus_session.h"
#include "db/bundle_list_store.h"
#include "db/corpus.h"
#include "db/session_store.h"
#include "schema/error.h"

namespace prosodb::studio {

namespace {

constexpr schema::BundleStatus kNoteStatuses[] = {schema::BundleStatus::kTodo,
                                                  schema::BundleStatus::kInProgress,
                                                  schema::BundleStatus::kFinished};

}  // namespace

BundleNotesPanel::BundleNotesPanel(CorpusSession* session, QString author, QWidget* parent)
    : QDockWidget(tr("Bundle notes"), parent),
      m_session(session),
      m_author(author.isEmpty() ? QStringLiteral("prosodb") : std::move(author)),
      m_title(new QLabel),
      m_annotator(new QComboBox),
      m_status(new QComboBox),
      m_comments(new QTreeWidget),
      m_text(new QLineEdit),
      m_add(new QPushButton(tr("Add"))),
      m_remove(new QPushButton(tr("Remove"))),
      m_message(new QLabel) {
    setObjectName(QStringLiteral("bundleNotes"));
    m_annotator->setEditable(true);
    m_annotator->setInsertPolicy(QComboBox::NoInsert);
    m_annotator->setToolTip(tr("Who annotates the bundle; empty: nobody"));
    for (schema::BundleStatus s : kNoteStatuses)
        m_status->addItem(tr(schema::bundleStatusName(s).data()), static_cast<int>(s));
    m_comments->setRootIsDecorated(false);
    m_comments->setHeaderLabels({tr("Time"), tr("Author"), tr("At (s)"), tr("Comment")});
    m_comments->header()->setStretchLastSection(true);
    m_text->setPlaceholderText(tr("New comment"));
    auto* atCursor = new QCheckBox(tr("At the cursor"));
    m_message->setWordWrap(true);
    auto* form = new QFormLayout;
    form->addRow(tr("Annotator"), m_annotator);
    form->addRow(tr("Status"), m_status);
    auto* entry = new QHBoxLayout;
    entry->addWidget(m_text, 1);
    entry->addWidget(atCursor);
    entry->addWidget(m_add);
    entry->addWidget(m_remove);
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_title);
    layout->addLayout(form);
    layout->addWidget(m_comments, 1);
    layout->addLayout(entry);
    layout->addWidget(m_message);
    setWidget(body);
    connect(m_annotator->lineEdit(), &QLineEdit::editingFinished, this,
            [this] { assign(m_annotator->currentText().trimmed()); });
    connect(m_annotator, &QComboBox::activated, this,
            [this] { assign(m_annotator->currentText().trimmed()); });
    connect(m_status, &QComboBox::activated, this, [this](int i) {
        setStatus(static_cast<schema::BundleStatus>(m_status->itemData(i).toInt()));
    });
    const auto add = [this, atCursor] {
        if (addComment(m_text->text(), atCursor->isChecked())) m_text->clear();
    };
    connect(m_add, &QPushButton::clicked, this, add);
    connect(m_text, &QLineEdit::returnPressed, this, add);
    connect(m_remove, &QPushButton::clicked, this,
            [this] { removeComment(m_comments->indexOfTopLevelItem(m_comments->currentItem())); });
    if (session) {
        connect(session, &CorpusSession::aboutToClose, this, [this] { setBundle(0); });
    }
    setBundle(0);
}

void BundleNotesPanel::setBundle(schema::RowId bundleId) {
    m_bundle = bundleId;
    m_message->clear();
    reload();
}

void BundleNotesPanel::setPosition(std::optional<double> seconds) {
    m_position = seconds;
}

QString BundleNotesPanel::message() const {
    return m_message->text();
}

int BundleNotesPanel::commentCount() const {
    return m_comments->topLevelItemCount();
}

void BundleNotesPanel::reload() {
    db::Corpus* corpus = m_session ? m_session->corpus() : nullptr;
    m_comments->clear();
    const QSignalBlocker blockAnnotator(m_annotator);
    const QSignalBlocker blockStatus(m_status);
    m_annotator->clear();
    widget()->setEnabled(corpus && m_bundle != 0);
    if (!corpus || m_bundle == 0) {
        m_title->setText(tr("No bundle open"));
        return;
    }
    const schema::BundleWork work = corpus->bundleLists().work(m_bundle);
    m_title->setText(QString::fromStdString(work.session + "/" + work.bundle));
    std::set<std::string> names;
    for (const schema::BundleWork& w : corpus->bundleLists().list())
        if (!w.annotator.empty()) names.insert(w.annotator);
    m_annotator->addItem(QString());
    for (const std::string& n : names) m_annotator->addItem(QString::fromStdString(n));
    m_annotator->setCurrentText(QString::fromStdString(work.annotator));
    m_status->setCurrentIndex(m_status->findData(static_cast<int>(work.status)));
    for (const schema::BundleComment& c : corpus->bundleLists().comments(m_bundle)) {
        auto* item = new QTreeWidgetItem(
            {QString::fromStdString(c.time), QString::fromStdString(c.author),
             c.positionSeconds ? QString::number(*c.positionSeconds, 'f', 3) : QString(),
             QString::fromStdString(c.text)});
        item->setData(0, Qt::UserRole, QVariant::fromValue<qlonglong>(c.id));
        item->setToolTip(3, item->text(3));
        m_comments->addTopLevelItem(item);
    }
    m_remove->setEnabled(m_comments->topLevelItemCount() > 0);
}

bool BundleNotesPanel::write(const std::function<void()>& change) {
    db::Corpus* corpus = m_session ? m_session->corpus() : nullptr;
    if (!corpus || m_bundle == 0) {
        m_message->setText(tr("No bundle open"));
        return false;
    }
    try {
        change();
    } catch (const schema::Error& e) {
        m_message->setText(QString::fromStdString(e.what()));
        reload();
        return false;
    }
    m_message->clear();
    reload();
    emit workChanged(m_bundle);
    return true;
}

bool BundleNotesPanel::assign(const QString& annotator) {
    db::Corpus* corpus = m_session ? m_session->corpus() : nullptr;
    if (corpus && m_bundle != 0 &&
        corpus->bundleLists().work(m_bundle).annotator == annotator.toStdString())
        return true;
    return write([&] {
        const std::vector<schema::RowId> ids{m_bundle};
        m_session->corpus()->bundleLists().assign(ids, annotator.toStdString());
    });
}

bool BundleNotesPanel::setStatus(schema::BundleStatus status) {
    return write([&] {
        const std::vector<schema::RowId> ids{m_bundle};
        m_session->corpus()->bundleLists().setStatus(ids, status);
    });
}

bool BundleNotesPanel::addComment(const QString& text, bool atPosition) {
    return write([&] {
        schema::BundleComment c;
        c.bundleId = m_bundle;
        c.author = m_author.toStdString();
        c.text = text.trimmed().toStdString();
        if (atPosition) c.positionSeconds = m_position;
        m_session->corpus()->bundleLists().addComment(c);
    });
}

bool BundleNotesPanel::removeComment(int row) {
    QTreeWidgetItem* item = m_comments->topLevelItem(row);
    if (!item) {
        m_message->setText(tr("Choose a comment to remove"));
        return false;
    }
    const schema::RowId id = item->data(0, Qt::UserRole).toLongLong();
    return write([&] { m_session->corpus()->bundleLists().removeComment(id); });
}

}  // namespace prosodb::studio
