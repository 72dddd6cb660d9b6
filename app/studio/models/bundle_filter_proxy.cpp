// app/studio/models/bundle_filter_proxy.cpp: which tree rows the filters let through.
#include "app/studio/models/bundle_filter_proxy.h"

#include "app/studio/models/corpus_tree_model.h"

namespace prosodb::studio {

BundleFilterProxy::BundleFilterProxy(QObject* parent) : QSortFilterProxyModel(parent) {
    // A speaker or session is shown when one of its bundles is.
    setRecursiveFilteringEnabled(true);
}

void BundleFilterProxy::setNameFilter(const QString& text) {
    m_name = text;
    invalidateFilter();
}

void BundleFilterProxy::setAnnotatorFilter(const std::optional<QString>& annotator) {
    m_annotator = annotator;
    invalidateFilter();
}

void BundleFilterProxy::setStatusFilter(std::optional<schema::BundleStatus> status) {
    m_status = status;
    invalidateFilter();
}

bool BundleFilterProxy::filtering() const {
    return !m_name.isEmpty() || m_annotator || m_status;
}

bool BundleFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
    if (!filtering()) return true;
    const QModelIndex index = sourceModel()->index(sourceRow, 0, sourceParent);
    if (index.data(CorpusTreeModel::kKindRole).toInt() != static_cast<int>(CorpusNodeKind::kBundle))
        return false;
    if (!m_name.isEmpty() &&
        !index.data(Qt::DisplayRole).toString().contains(m_name, Qt::CaseInsensitive))
        return false;
    if (m_annotator && index.data(CorpusTreeModel::kAnnotatorRole).toString() != *m_annotator)
        return false;
    if (m_status && index.data(CorpusTreeModel::kStatusRole).toInt() != static_cast<int>(*m_status))
        return false;
    return true;
}

}  // namespace prosodb::studio
