// app/studio/views/boundary_editor.h: the signal view's annotation editing, EMU-webApp style: the
// preselected boundary, drags, key moves, snapping, split/merge, events and labels, undo/redo.
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "schema/hierarchy.h"
#include "schema/session.h"

class QKeyEvent;

namespace prosodb::db {
class AnnotationEditor;
}

namespace prosodb::studio {

struct BundleData;
class CorpusSession;

// A boundary of a SEGMENT level, or an EVENT. `sample` is the first sample after a boundary
// (a segment ending there has its last sample at sample - 1) or the event's point.
struct Boundary {
    QString level;
    schema::LevelType type = schema::LevelType::kSegment;
    std::int64_t sample = 0;
    std::optional<std::int64_t> left;   // SEGMENT: the item ending at the boundary, if any.
    std::optional<std::int64_t> right;  // SEGMENT: the item starting at it; EVENT: the event.
};

enum class SnapTarget { kZeroCrossing, kLevelAbove, kLevelBelow };

// Every edit goes through db::AnnotationEditor (one transaction, validated, logged), so the
// store is the truth: after an edit the open bundle's annotation is read again and handed to
// the view through annotationChanged. A refused edit changes nothing and emits refused() with
// the store's message; no edit throws. Edits do nothing (refused) until a session with an open
// corpus and a bundle are set. Not thread-safe: GUI thread only.
class BoundaryEditor : public QObject {
    Q_OBJECT
public:
    // Asks for a label: title, the legal labels (empty: any) and the current label; nullopt
    // cancels.
    using LabelPrompt =
        std::function<std::optional<QString>(const QString&, const QStringList&, const QString&)>;

    explicit BoundaryEditor(QObject* parent = nullptr);

    // Where edits go: the corpus open in `session` at the time of each edit (nullptr, or a
    // session destroyed before the editor: none), and who edits (empty: "studio").
    void setSession(CorpusSession* session, const QString& user);
    // The session and user edits go to; track layers correct tracks through them too.
    CorpusSession* session() const;
    const QString& user() const { return m_user; }
    // The bundle shown (nullptr: none), kept until the next call; levels in display order, top
    // to bottom. Clears the preselection.
    void setBundle(const BundleData* data, std::vector<QString> levelOrder);
    // How Enter and F2 ask for labels; unset, they are refused.
    void setLabelPrompt(LabelPrompt prompt) { m_prompt = std::move(prompt); }

    // Drags snap to zero crossings, or to the nearest boundary of the timed levels above and
    // below (within the drag's tolerance), besides what Ctrl and Alt ask for. Default off.
    void setSnapToZeroCrossings(bool on) { m_snapZero = on; }
    void setSnapToLevels(bool on) { m_snapLevels = on; }

    // The SEGMENT boundary or EVENT of `level` nearest `seconds`, within maxSeconds.
    std::optional<Boundary> nearest(const QString& level, double seconds, double maxSeconds) const;
    const std::optional<Boundary>& preselected() const { return m_preselected; }
    // The boundary keys act on, as the one nearest the mouse is in the EMU-webApp.
    void preselect(std::optional<Boundary> boundary);
    // The level Enter adds to and F2 labels on (the tier last under the mouse).
    void setCurrentLevel(const QString& level) { m_currentLevel = level; }
    const QString& currentLevel() const { return m_currentLevel; }

    // Seconds of a boundary and back (emuR's convention), at the open bundle's rate.
    double secondsOf(const Boundary& boundary) const;
    std::int64_t sampleAt(schema::LevelType type, double seconds) const;
    // The first sample after the zero crossing nearest `sample` (a sign change between it and
    // the sample before it); nullopt when the audio has none or is not loaded.
    std::optional<std::int64_t> nearestZeroCrossing(std::int64_t sample) const;
    // The nearest boundary or event position on the timed level above or below `level` in
    // display order; nullopt when there is no such level or it has no items.
    std::optional<std::int64_t> nearestOnNeighbourLevel(const QString& level,
                                                        std::int64_t sample,
                                                        bool above) const;
    // Where a drag released at `sample` lands: snapped to the nearest zero crossing when
    // zeroCrossing (or the toggle), else to a neighbour level's boundary within tolerance
    // samples when levels (or the toggle).
    std::int64_t dragTarget(const QString& level,
                            std::int64_t sample,
                            bool zeroCrossing,
                            bool levels,
                            std::int64_t tolerance) const;

    // The edits; true when done, false when refused (refused() says why).
    bool moveBoundary(const Boundary& boundary, std::int64_t sample);
    // Moves the preselected boundary by `samples` (negative: earlier).
    bool movePreselectedBy(std::int64_t samples);
    bool snapPreselected(SnapTarget target);
    // SEGMENT level: splits the segment holding `sample` there; EVENT level: adds an event.
    bool addBoundary(const QString& level, std::int64_t sample, const QString& label);
    // SEGMENT: merges the two segments either side; EVENT: deletes it.
    bool deleteBoundary(const Boundary& boundary);
    bool setLabel(const QString& level, std::int64_t localId, const QString& label);
    bool undo();
    bool redo();

    // The legal labels of a level's own attribute (empty: any label).
    QStringList legalLabels(const QString& level) const;
    // Arrow keys (1 sample; with Shift 1 ms), x/t/b snapping, Backspace/Delete, Enter (add at
    // the cursor `cursorSeconds`), F2 (label). true when the key was an editing key.
    bool handleKey(const QKeyEvent& event, std::optional<double> cursorSeconds);

signals:
    // The open bundle's annotation as stored after an edit, undo or redo.
    void annotationChanged(const schema::Annotation& annotation);
    // Any bundle's annotation changed (an undo may reach a bundle not shown); `what` says how
    // ("Phonetic 147: start 3749 -> 3800", "undid: ...").
    void edited(schema::RowId bundleId, const QString& what);
    void refused(const QString& message);
    void preselectionChanged();

private:
    // Runs one edit of the open bundle, turning a schema::Error into refused().
    bool run(const std::function<void(db::AnnotationEditor&)>& edit);
    bool runUndo(bool redo);
    // Whether a session with an open corpus is set: what every edit needs first.
    bool hasCorpus() const;
    void reread();
    bool refuse(const QString& message);
    const schema::Item* itemAt(const QString& level, std::int64_t sample) const;
    std::vector<Boundary> boundaries(const QString& level) const;
    bool editLabel(std::optional<double> cursorSeconds);
    bool addAtCursor(std::optional<double> cursorSeconds);

    QPointer<CorpusSession> m_session;
    QString m_user;
    const BundleData* m_data = nullptr;
    std::vector<QString> m_levelOrder;
    std::optional<Boundary> m_preselected;
    QString m_currentLevel;
    LabelPrompt m_prompt;
    bool m_snapZero = false;
    bool m_snapLevels = false;
};

}  // namespace prosodb::studio
