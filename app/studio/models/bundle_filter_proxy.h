// app/studio/models/bundle_filter_proxy.h: the corpus tree filtered to the bundles a person looks
// for, by name, annotator and status, with the sessions and speakers that hold them.
#pragma once

#include <QSortFilterProxyModel>
#include <optional>

#include "schema/bundle_list.h"

namespace prosodb::studio {

// Over a CorpusTreeModel. With no filter set every row shows; otherwise a bundle shows when it
// passes every filter that is set, and a speaker or session shows only for the bundles it holds.
class BundleFilterProxy : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit BundleFilterProxy(QObject* parent = nullptr);

    // Bundles whose name contains `text` (case ignored); empty: any name.
    void setNameFilter(const QString& text);
    // Bundles of this annotator ("" for those assigned to nobody); nullopt: anyone's.
    void setAnnotatorFilter(const std::optional<QString>& annotator);
    // Bundles of this status; nullopt: any.
    void setStatusFilter(std::optional<schema::BundleStatus> status);
    bool filtering() const;

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    QString m_name;
    std::optional<QString> m_annotator;
    std::optional<schema::BundleStatus> m_status;
};

}  // namespace prosodb::studio
