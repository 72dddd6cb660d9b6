// app/studio/views/boundary_editor.cpp: finding, snapping and editing boundaries through the store.
#include "app/studio/views/boundary_editor.h"

#include <QKeyEvent>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "app/studio/models/bundle_data.h"
#include "app/studio/models/corpus_session.h"
#include "db/annotation_editor.h"
#include "db/corpus.h"
#include "db/edit_log.h"
#include "db/hierarchy_store.h"
#include "schema/error.h"
#include "schema/time.h"

namespace prosodb::studio {

namespace {

bool contiguous(const schema::Item& a, const schema::Item& b) {
    return *a.sampleStart + *a.sampleDur + 1 == *b.sampleStart;
}

// First and last sample an item covers, when it has times.
std::optional<std::pair<std::int64_t, std::int64_t>> spanOf(const schema::Item& i) {
    if (i.sampleStart && i.sampleDur)
        return std::pair(*i.sampleStart, *i.sampleStart + *i.sampleDur);
    if (i.samplePoint) return std::pair(*i.samplePoint, *i.samplePoint);
    if (i.derivedStart && i.derivedEnd) return std::pair(*i.derivedStart, *i.derivedEnd);
    return std::nullopt;
}

}  // namespace

BoundaryEditor::BoundaryEditor(QObject* parent) : QObject(parent) {}

void BoundaryEditor::setSession(CorpusSession* session, const QString& user) {
    m_session = session;
    m_user = user.isEmpty() ? QStringLiteral("studio") : user;
}

CorpusSession* BoundaryEditor::session() const {
    return m_session;
}

void BoundaryEditor::setBundle(const BundleData* data, std::vector<QString> levelOrder) {
    m_data = data;
    m_levelOrder = std::move(levelOrder);
    m_preselected.reset();
    emit preselectionChanged();
}

void BoundaryEditor::preselect(std::optional<Boundary> boundary) {
    const bool same = boundary.has_value() == m_preselected.has_value() &&
                      (!boundary || (boundary->level == m_preselected->level &&
                                     boundary->sample == m_preselected->sample));
    m_preselected = std::move(boundary);
    if (!same) emit preselectionChanged();
}

double BoundaryEditor::secondsOf(const Boundary& b) const {
    const double rate = m_data ? m_data->bundle.sampleRate : 1.0;
    return b.type == schema::LevelType::kEvent ? schema::eventSeconds(b.sample, rate)
                                               : schema::segmentStartSeconds(b.sample, rate);
}

std::int64_t BoundaryEditor::sampleAt(schema::LevelType type, double seconds) const {
    const double rate = m_data ? m_data->bundle.sampleRate : 1.0;
    // A boundary at t seconds is half a sample before its first sample (schema/time.h).
    return schema::secondsToSample(seconds + (type == schema::LevelType::kEvent ? 0.0 : 0.5 / rate),
                                   rate);
}

std::vector<Boundary> BoundaryEditor::boundaries(const QString& level) const {
    std::vector<Boundary> out;
    if (!m_data) return out;
    const schema::LevelDef* def = m_data->definitions.findLevel(level.toStdString());
    if (!def || def->type == schema::LevelType::kItem) return out;
    std::vector<const schema::Item*> items;
    for (const schema::Item& i : m_data->annotation.items) {
        if (i.level == def->name && (i.samplePoint || (i.sampleStart && i.sampleDur)))
            items.push_back(&i);
    }
    std::sort(items.begin(), items.end(), [](auto* a, auto* b) { return a->seqIdx < b->seqIdx; });
    for (std::size_t k = 0; k < items.size(); ++k) {
        const schema::Item& i = *items[k];
        if (def->type == schema::LevelType::kEvent) {
            out.push_back({level, def->type, *i.samplePoint, std::nullopt, i.localId});
            continue;
        }
        const bool joined = k > 0 && contiguous(*items[k - 1], i);
        out.push_back({level, def->type, *i.sampleStart,
                       joined ? std::optional(items[k - 1]->localId) : std::nullopt, i.localId});
        if (k + 1 == items.size() || !contiguous(i, *items[k + 1])) {
            out.push_back(
                {level, def->type, *i.sampleStart + *i.sampleDur + 1, i.localId, std::nullopt});
        }
    }
    return out;
}

std::optional<Boundary> BoundaryEditor::nearest(const QString& level,
                                                double seconds,
                                                double maxSeconds) const {
    std::optional<Boundary> best;
    double bestDistance = maxSeconds;
    for (const Boundary& b : boundaries(level)) {
        const double d = std::abs(secondsOf(b) - seconds);
        if (d <= bestDistance) {
            bestDistance = d;
            best = b;
        }
    }
    return best;
}

std::optional<std::int64_t> BoundaryEditor::nearestZeroCrossing(std::int64_t sample) const {
    if (!m_data || m_data->mono.size() < 2) return std::nullopt;
    const auto& m = m_data->mono;
    const auto n = static_cast<std::int64_t>(m.size());
    auto crosses = [&](std::int64_t i) {
        return i >= 1 && i < n &&
               (m[static_cast<std::size_t>(i - 1)] < 0) != (m[static_cast<std::size_t>(i)] < 0);
    };
    const std::int64_t s = std::clamp<std::int64_t>(sample, 1, n - 1);
    for (std::int64_t d = 0; s - d >= 1 || s + d < n; ++d) {
        if (crosses(s - d)) return s - d;
        if (crosses(s + d)) return s + d;
    }
    return std::nullopt;
}

std::optional<std::int64_t> BoundaryEditor::nearestOnNeighbourLevel(const QString& level,
                                                                    std::int64_t sample,
                                                                    bool above) const {
    if (!m_data) return std::nullopt;
    std::vector<QString> timed;
    for (const QString& l : m_levelOrder) {
        const schema::LevelDef* def = m_data->definitions.findLevel(l.toStdString());
        if (def && def->type != schema::LevelType::kItem) timed.push_back(l);
    }
    const auto at = std::find(timed.begin(), timed.end(), level);
    if (at == timed.end() || (above && at == timed.begin()) || (!above && at + 1 == timed.end()))
        return std::nullopt;
    std::optional<std::int64_t> best;
    for (const Boundary& b : boundaries(above ? *(at - 1) : *(at + 1))) {
        if (!best || std::abs(b.sample - sample) < std::abs(*best - sample)) best = b.sample;
    }
    return best;
}

std::int64_t BoundaryEditor::dragTarget(const QString& level,
                                        std::int64_t sample,
                                        bool zeroCrossing,
                                        bool levels,
                                        std::int64_t tolerance) const {
    if (zeroCrossing || m_snapZero) {
        if (auto z = nearestZeroCrossing(sample)) return *z;
    }
    if (levels || m_snapLevels) {
        std::optional<std::int64_t> best;
        for (bool above : {true, false}) {
            const auto s = nearestOnNeighbourLevel(level, sample, above);
            if (s && std::abs(*s - sample) <= tolerance &&
                (!best || std::abs(*s - sample) < std::abs(*best - sample)))
                best = s;
        }
        if (best) return *best;
    }
    return sample;
}

bool BoundaryEditor::refuse(const QString& message) {
    emit refused(message);
    return false;
}

bool BoundaryEditor::run(const std::function<void(db::AnnotationEditor&)>& edit) {
    if (!hasCorpus() || !m_data) return refuse(tr("No bundle is open to edit."));
    db::Corpus& corpus = *m_session->corpus();
    try {
        db::AnnotationEditor editor(corpus, m_user.toStdString());
        edit(editor);
    } catch (const schema::Error& e) {
        return refuse(QString::fromStdString(e.where() + ": " + e.message()));
    }
    reread();
    const auto log = corpus.editLog().entries(m_data->bundle.id, 1);
    emit edited(m_data->bundle.id,
                log.empty() ? QString() : QString::fromStdString(db::describeEdit(log.back())));
    return true;
}

bool BoundaryEditor::hasCorpus() const {
    return m_session && m_session->isOpen();
}

void BoundaryEditor::reread() {
    emit annotationChanged(m_session->corpus()->hierarchy().readAnnotation(m_data->bundle.id));
}

bool BoundaryEditor::moveBoundary(const Boundary& b, std::int64_t sample) {
    const std::string level = b.level.toStdString();
    const bool done = run([&](db::AnnotationEditor& e) {
        const schema::RowId bundle = m_data->bundle.id;
        if (b.type == schema::LevelType::kEvent) {
            e.moveEvent(bundle, level, *b.right, sample);
        } else if (b.left) {
            e.moveBoundary(bundle, level, *b.left, db::BoundarySide::kEnd, sample);
        } else {
            e.moveBoundary(bundle, level, *b.right, db::BoundarySide::kStart, sample);
        }
    });
    if (done) {
        Boundary moved = b;
        moved.sample = sample;
        preselect(moved);
    }
    return done;
}

bool BoundaryEditor::movePreselectedBy(std::int64_t samples) {
    if (!m_preselected) return refuse(tr("No boundary is preselected: point at one first."));
    return moveBoundary(*m_preselected, m_preselected->sample + samples);
}

bool BoundaryEditor::snapPreselected(SnapTarget target) {
    if (!m_preselected) return refuse(tr("No boundary is preselected: point at one first."));
    const Boundary b = *m_preselected;
    const std::optional<std::int64_t> to =
        target == SnapTarget::kZeroCrossing
            ? nearestZeroCrossing(b.sample)
            : nearestOnNeighbourLevel(b.level, b.sample, target == SnapTarget::kLevelAbove);
    if (!to) {
        return refuse(
            target == SnapTarget::kZeroCrossing
                ? tr("The audio has no zero crossing to snap to.")
                : tr("There is no timed level %1 %2 to snap to.")
                      .arg(target == SnapTarget::kLevelAbove ? tr("above") : tr("below"), b.level));
    }
    if (*to == b.sample) return true;
    return moveBoundary(b, *to);
}

const schema::Item* BoundaryEditor::itemAt(const QString& level, std::int64_t sample) const {
    if (!m_data) return nullptr;
    for (const schema::Item& i : m_data->annotation.items) {
        const auto span = spanOf(i);
        if (QString::fromStdString(i.level) == level && span && span->first <= sample &&
            sample <= span->second)
            return &i;
    }
    return nullptr;
}

bool BoundaryEditor::addBoundary(const QString& level, std::int64_t sample, const QString& label) {
    const schema::LevelDef* def =
        m_data ? m_data->definitions.findLevel(level.toStdString()) : nullptr;
    if (!def) return refuse(tr("No level %1 to add to.").arg(level));
    if (def->type == schema::LevelType::kItem) {
        return refuse(tr("%1 is an ITEM level: its times come from the levels below.").arg(level));
    }
    if (def->type == schema::LevelType::kEvent) {
        return run([&](db::AnnotationEditor& e) {
            e.addEvent(m_data->bundle.id, def->name, sample, label.toStdString());
        });
    }
    const schema::Item* item = itemAt(level, sample);
    if (!item) {
        return refuse(
            tr("No %1 segment at %2 s to split.")
                .arg(level)
                .arg(schema::segmentStartSeconds(sample, m_data->bundle.sampleRate), 0, 'f', 4));
    }
    const std::int64_t localId = item->localId;
    const bool done = run([&](db::AnnotationEditor& e) {
        e.splitSegment(m_data->bundle.id, def->name, localId, sample, label.toStdString());
    });
    if (done)
        preselect(
            nearest(level, schema::segmentStartSeconds(sample, m_data->bundle.sampleRate), 0.0));
    return done;
}

bool BoundaryEditor::deleteBoundary(const Boundary& b) {
    const std::string level = b.level.toStdString();
    if (b.type == schema::LevelType::kSegment && !(b.left && b.right)) {
        return refuse(
            tr("The boundary at %1 s has a %2 segment on one side only: there is nothing to merge.")
                .arg(secondsOf(b), 0, 'f', 4)
                .arg(b.level));
    }
    const bool done = run([&](db::AnnotationEditor& e) {
        if (b.type == schema::LevelType::kEvent) {
            e.deleteEvent(m_data->bundle.id, level, *b.right);
        } else {
            e.mergeSegments(m_data->bundle.id, level, *b.left);
        }
    });
    if (done) preselect(std::nullopt);
    return done;
}

bool BoundaryEditor::setLabel(const QString& level, std::int64_t localId, const QString& label) {
    return run([&](db::AnnotationEditor& e) {
        e.setLabel(m_data->bundle.id, level.toStdString(), localId, "", label.toStdString());
    });
}

bool BoundaryEditor::runUndo(bool redo) {
    if (!hasCorpus()) return refuse(tr("No corpus is open."));
    std::optional<schema::EditRecord> record;
    try {
        db::AnnotationEditor editor(*m_session->corpus(), m_user.toStdString());
        record = redo ? editor.redo() : editor.undo();
    } catch (const schema::Error& e) {
        return refuse(QString::fromStdString(e.where() + ": " + e.message()));
    }
    if (!record)
        return refuse(redo ? tr("There is no undone edit to redo.")
                           : tr("There is no edit to undo."));
    preselect(std::nullopt);
    if (m_data && record->bundleId == m_data->bundle.id) reread();
    const QString what = QString::fromStdString(db::describeEdit(*record));
    if (record->bundleId)
        emit edited(*record->bundleId, (redo ? tr("redid: %1") : tr("undid: %1")).arg(what));
    return true;
}

bool BoundaryEditor::undo() {
    return runUndo(false);
}
bool BoundaryEditor::redo() {
    return runUndo(true);
}

QStringList BoundaryEditor::legalLabels(const QString& level) const {
    QStringList out;
    const schema::LevelDef* def =
        m_data ? m_data->definitions.findLevel(level.toStdString()) : nullptr;
    if (def && !def->attributes.empty()) {
        for (const std::string& l : def->attributes.front().legalLabels)
            out << QString::fromStdString(l);
    }
    return out;
}

bool BoundaryEditor::addAtCursor(std::optional<double> cursorSeconds) {
    if (m_currentLevel.isEmpty())
        return refuse(tr("Point at a tier first: Enter adds a boundary there."));
    if (!cursorSeconds)
        return refuse(tr("Click where the boundary goes first: Enter adds it at the cursor."));
    const schema::LevelDef* def =
        m_data ? m_data->definitions.findLevel(m_currentLevel.toStdString()) : nullptr;
    if (!def) return refuse(tr("No bundle is open to edit."));
    if (!m_prompt) return refuse(tr("No way to ask for the new item's label."));
    const auto label = m_prompt(tr("Label of the new %1 item").arg(m_currentLevel),
                                legalLabels(m_currentLevel), QString());
    if (!label) return false;
    return addBoundary(m_currentLevel, sampleAt(def->type, *cursorSeconds), *label);
}

bool BoundaryEditor::editLabel(std::optional<double> cursorSeconds) {
    const schema::Item* item = nullptr;
    if (m_preselected && m_preselected->type == schema::LevelType::kEvent &&
        m_preselected->level == m_currentLevel) {
        item = itemAt(m_currentLevel, m_preselected->sample);
    } else if (cursorSeconds && m_data) {
        item = itemAt(m_currentLevel, sampleAt(schema::LevelType::kSegment, *cursorSeconds));
    }
    if (!item)
        return refuse(tr("No item on %1 at the cursor to label.")
                          .arg(m_currentLevel.isEmpty() ? tr("any tier") : m_currentLevel));
    if (!m_prompt) return refuse(tr("No way to ask for the label."));
    const std::string* current = item->label(item->level);
    const std::int64_t localId = item->localId;
    const auto label = m_prompt(tr("Label of %1 item %2").arg(m_currentLevel).arg(localId),
                                legalLabels(m_currentLevel),
                                current ? QString::fromStdString(*current) : QString());
    if (!label) return false;
    return setLabel(m_currentLevel, localId, *label);
}

bool BoundaryEditor::handleKey(const QKeyEvent& event, std::optional<double> cursorSeconds) {
    const Qt::KeyboardModifiers mods = event.modifiers() & ~Qt::KeypadModifier;
    if (mods & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) return false;
    const bool shift = mods & Qt::ShiftModifier;
    const double rate = m_data ? m_data->bundle.sampleRate : 1000.0;
    const std::int64_t step = shift ? std::max<std::int64_t>(1, std::llround(rate / 1000.0)) : 1;
    switch (event.key()) {
        case Qt::Key_Left:
            movePreselectedBy(-step);
            return true;
        case Qt::Key_Right:
            movePreselectedBy(step);
            return true;
        case Qt::Key_X:
            snapPreselected(SnapTarget::kZeroCrossing);
            return true;
        case Qt::Key_T:
            snapPreselected(SnapTarget::kLevelAbove);
            return true;
        case Qt::Key_B:
            snapPreselected(SnapTarget::kLevelBelow);
            return true;
        case Qt::Key_Backspace:
        case Qt::Key_Delete:
            if (m_preselected) {
                deleteBoundary(*m_preselected);
            } else {
                refuse(tr("No boundary is preselected: point at one first."));
            }
            return true;
        case Qt::Key_Return:
        case Qt::Key_Enter:
            addAtCursor(cursorSeconds);
            return true;
        case Qt::Key_F2:
            editLabel(cursorSeconds);
            return true;
        default:
            return false;
    }
}

}  // namespace prosodb::studio
