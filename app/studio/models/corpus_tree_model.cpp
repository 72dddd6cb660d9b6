// app/studio/models/corpus_tree_model.cpp: building the speaker/session/bundle tree.
#include "app/studio/models/corpus_tree_model.h"

#include <set>
#include <unordered_map>

#include "db/bundle_list_store.h"
#include "db/session_store.h"

namespace prosodb::studio {

CorpusTreeModel::CorpusTreeModel(QObject* parent) : QAbstractItemModel(parent) {}

void CorpusTreeModel::clear() {
    beginResetModel();
    m_nodes.clear();
    m_roots.clear();
    m_bundles = 0;
    endResetModel();
}

void CorpusTreeModel::load(db::Corpus& corpus) {
    const std::vector<schema::Speaker> speakers = corpus.sessions().speakers();
    const std::vector<schema::Session> sessions = corpus.sessions().sessions();
    const std::vector<schema::Bundle> bundles = corpus.sessions().bundles();
    std::unordered_map<schema::RowId, schema::BundleWork> work;
    for (schema::BundleWork& w : corpus.bundleLists().list())
        work.emplace(w.bundleId, std::move(w));

    beginResetModel();
    m_nodes.clear();
    m_roots.clear();
    m_nodes.reserve(speakers.size() + sessions.size() + bundles.size() + 1);
    auto add = [this](CorpusNodeKind kind, schema::RowId id, int parent, QString name,
                      QString detail) {
        Node node;
        node.kind = kind;
        node.id = id;
        node.parent = parent;
        node.name = std::move(name);
        node.detail = std::move(detail);
        const int at = static_cast<int>(m_nodes.size());
        if (node.parent < 0) {
            node.row = static_cast<int>(m_roots.size());
            m_roots.push_back(at);
        } else {
            std::vector<int>& siblings = m_nodes[static_cast<std::size_t>(node.parent)].children;
            node.row = static_cast<int>(siblings.size());
            siblings.push_back(at);
        }
        m_nodes.push_back(std::move(node));
        return at;
    };
    std::unordered_map<schema::RowId, int> speakerNode;
    for (const schema::Speaker& s : speakers) {
        speakerNode[s.id] =
            add(CorpusNodeKind::kSpeaker, s.id, -1, QString::fromStdString(s.name), {});
    }
    int noSpeaker = -1;
    std::unordered_map<schema::RowId, int> sessionNode;
    for (const schema::Session& s : sessions) {
        int parent = -1;
        if (s.speakerId && speakerNode.count(*s.speakerId)) {
            parent = speakerNode[*s.speakerId];
        } else {
            if (noSpeaker < 0)
                noSpeaker = add(CorpusNodeKind::kSpeaker, 0, -1, tr("(no speaker)"), {});
            parent = noSpeaker;
        }
        const QString detail =
            QString::fromStdString(s.condition) + tr(", repetition %1").arg(s.repetition);
        sessionNode[s.id] =
            add(CorpusNodeKind::kSession, s.id, parent, QString::fromStdString(s.name), detail);
    }
    m_bundles = 0;
    for (const schema::Bundle& b : bundles) {
        auto it = sessionNode.find(b.sessionId);
        if (it == sessionNode.end()) continue;
        const QString detail =
            tr("%1 s, %2 Hz").arg(b.durationSeconds(), 0, 'f', 2).arg(b.sampleRate, 0, 'f', 0);
        const int at =
            add(CorpusNodeKind::kBundle, b.id, it->second, QString::fromStdString(b.name), detail);
        if (auto w = work.find(b.id); w != work.end()) {
            Node& n = m_nodes[static_cast<std::size_t>(at)];
            n.annotator = QString::fromStdString(w->second.annotator);
            n.status = w->second.status;
            n.comments = w->second.comments;
        }
        ++m_bundles;
    }
    for (Node& n : m_nodes) {
        if (n.kind == CorpusNodeKind::kSpeaker)
            n.detail = tr("%n session(s)", nullptr, static_cast<int>(n.children.size()));
    }
    endResetModel();
}

void CorpusTreeModel::updateWork(db::Corpus& corpus, schema::RowId bundleId) {
    const QModelIndex index = bundleIndex(bundleId);
    if (!index.isValid()) return;
    const schema::BundleWork w = corpus.bundleLists().work(bundleId);
    Node& n = m_nodes[static_cast<std::size_t>(index.internalId())];
    n.annotator = QString::fromStdString(w.annotator);
    n.status = w.status;
    n.comments = w.comments;
    emit dataChanged(index.siblingAtColumn(kAnnotatorColumn), index.siblingAtColumn(kStatusColumn));
}

QStringList CorpusTreeModel::annotators() const {
    std::set<QString> names;
    for (const Node& n : m_nodes)
        if (n.kind == CorpusNodeKind::kBundle && !n.annotator.isEmpty()) names.insert(n.annotator);
    return QStringList(names.begin(), names.end());
}

QModelIndex CorpusTreeModel::bundleIndex(schema::RowId bundleId) const {
    for (std::size_t i = 0; i < m_nodes.size(); ++i) {
        if (m_nodes[i].kind == CorpusNodeKind::kBundle && m_nodes[i].id == bundleId) {
            return createIndex(m_nodes[i].row, 0, static_cast<quintptr>(i));
        }
    }
    return {};
}

QModelIndex CorpusTreeModel::index(int row, int column, const QModelIndex& parent) const {
    if (row < 0 || column < 0 || column >= kColumns) return {};
    const std::vector<int>& list =
        parent.isValid() ? m_nodes[static_cast<std::size_t>(parent.internalId())].children
                         : m_roots;
    if (row >= static_cast<int>(list.size())) return {};
    return createIndex(row, column, static_cast<quintptr>(list[static_cast<std::size_t>(row)]));
}

QModelIndex CorpusTreeModel::parent(const QModelIndex& child) const {
    if (!child.isValid()) return {};
    const int p = m_nodes[static_cast<std::size_t>(child.internalId())].parent;
    if (p < 0) return {};
    return createIndex(m_nodes[static_cast<std::size_t>(p)].row, 0, static_cast<quintptr>(p));
}

int CorpusTreeModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid()) return static_cast<int>(m_roots.size());
    if (parent.column() != 0) return 0;
    return static_cast<int>(m_nodes[static_cast<std::size_t>(parent.internalId())].children.size());
}

int CorpusTreeModel::columnCount(const QModelIndex&) const {
    return kColumns;
}

QVariant CorpusTreeModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const Node& n = m_nodes[static_cast<std::size_t>(index.internalId())];
    switch (role) {
        case Qt::DisplayRole:
            switch (index.column()) {
                case kNameColumn:
                    return n.name;
                case kDetailColumn:
                    return n.detail;
                case kAnnotatorColumn:
                    return n.annotator;
                case kStatusColumn:
                    if (n.kind != CorpusNodeKind::kBundle) return {};
                    if (n.comments == 0) return tr(schema::bundleStatusName(n.status).data());
                    return (n.comments == 1 ? tr("%1 (1 comment)") : tr("%1 (%2 comments)"))
                        .arg(tr(schema::bundleStatusName(n.status).data()),
                             QString::number(n.comments));
                default:
                    return {};
            }
        case kAnnotatorRole:
            return n.annotator;
        case kStatusRole:
            return static_cast<int>(n.status);
        case kRowIdRole:
            return QVariant::fromValue<qlonglong>(n.id);
        case kKindRole:
            return static_cast<int>(n.kind);
        default:
            return {};
    }
}

QVariant CorpusTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case kNameColumn:
            return tr("Name");
        case kDetailColumn:
            return tr("Detail");
        case kAnnotatorColumn:
            return tr("Annotator");
        case kStatusColumn:
            return tr("Status");
        default:
            return {};
    }
}

}  // namespace prosodb::studio
