// app/studio/views/layers/tier_layer.h: one annotation level as a tier: SEGMENT items as intervals,
// EVENT items as points, ITEM levels spanning their derived times.
#pragma once

#include <QString>
#include <optional>
#include <vector>

#include "app/studio/views/layers/layer_widget.h"
#include "schema/hierarchy.h"

namespace prosodb::studio {

class BoundaryEditor;

// An item as the tier draws it, in seconds (emuR's convention, schema/time.h).
struct TierItem {
    std::int64_t localId = 0;
    double start = 0.0;
    double end = 0.0;  // == start for events.
    QString label;
};

class TierLayer : public LayerWidget {
    Q_OBJECT
public:
    // Takes the level's items out of `annotation` (those of other levels are ignored); ITEM
    // items without derived times are left out. Labels are the level's first attribute.
    TierLayer(TimeAxis* axis,
              const schema::LevelDef& level,
              const schema::Annotation& annotation,
              double rateHz,
              QWidget* parent = nullptr);

    // Takes the level's items again (after an edit) and repaints.
    void setAnnotation(const schema::Annotation& annotation);
    // Makes the tier editable (SEGMENT and EVENT levels): the boundary nearest the mouse, within
    // kGrabPixels, is preselected and drawn highlighted; pressing on it drags it, and the release
    // moves it (Ctrl: snapped to a zero crossing, Alt: to the nearest boundary of the timed level
    // above or below). ITEM tiers only tell the editor they are the current level.
    void setEditor(BoundaryEditor* editor);
    static constexpr int kGrabPixels = 6;
    // Where a drag would put the boundary now, while one is under way.
    std::optional<double> dragSeconds() const { return m_drag; }

    const QString& level() const { return m_level; }
    schema::LevelType type() const { return m_type; }
    const std::vector<TierItem>& items() const { return m_items; }
    // The item under time `seconds` (an event within 4 pixels), if any.
    std::optional<TierItem> itemAt(double seconds) const;
    // Items at least partly in view.
    int itemsInView() const;

protected:
    void paintContent(QPainter& painter) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    void paintPreselected(QPainter& painter);

    QString m_level;
    schema::LevelType m_type;
    double m_rate;
    std::vector<TierItem> m_items;  // By start time.
    BoundaryEditor* m_editor = nullptr;
    std::optional<double> m_drag;  // Seconds the dragged boundary is at.
    double m_pressX = 0.0;
    bool m_dragMoved = false;
};

}  // namespace prosodb::studio
