// app/studio/views/layers/spectrogram_layer.h: the spectrogram as Praat paints it, computed in
// tiles on the global thread pool for the zoom level in view and drawn as they arrive, with the
// bundle's formants (Praat's red speckle) and, optionally, its F0 over it.
#pragma once

#include <QHash>
#include <QImage>
#include <QSet>
#include <QSize>
#include <QString>
#include <memory>
#include <optional>

#include "app/studio/models/spectrogram_raster.h"
#include "app/studio/models/spectrogram_tile.h"
#include "app/studio/views/layers/layer_widget.h"
#include "schema/track.h"

namespace prosodb::studio {

class WaveformPyramid;

class SpectrogramLayer : public LayerWidget {
    Q_OBJECT
public:
    static constexpr int kTileColumns = 256;

    SpectrogramLayer(TimeAxis* axis, QWidget* parent = nullptr);

    void setSignal(std::shared_ptr<const WaveformPyramid> pyramid, double rateHz);
    // Applied at once: a change of view range, window or steps drops the tiles and recomputes
    // them; the grey scale settings only redraw. Settings that the signal's rate cannot
    // analyse (a window under two samples) leave the layer empty with the reason in its place.
    void setSettings(const SpectrogramSettings& settings);
    const SpectrogramSettings& settings() const { return m_settings; }
    // Why nothing is drawn (bad settings for this rate); empty when all is well.
    const QString& problem() const { return m_problem; }

    // The bundle's formant track (fm: one column per formant, Hz, 0 = absent) and F0 track
    // (Hz, 0 = unvoiced); nullopt when the bundle has none.
    void setFormants(std::optional<schema::Track> fm);
    void setPitch(std::optional<schema::Track> f0);
    // The bundle's intensity track (dB), which keeps formant dots out of silence (Praat's
    // formant dynamic range, 30 dB below the loudest frame in view); nullopt draws every frame.
    void setIntensity(std::optional<schema::Track> intensity);
    bool hasFormants() const { return m_formants.has_value(); }
    bool hasPitch() const { return m_pitch.has_value(); }
    void setShowFormants(bool on);
    void setShowPitch(bool on);
    bool showFormants() const { return m_showFormants; }
    bool showPitch() const { return m_showPitch; }

    // Level L of the view: the largest with grid step × 2^L not above one pixel's seconds (0
    // when frames are wider than pixels: then they are interpolated).
    int levelForView() const;
    // Seconds between the view's columns: the grid step × 2^levelForView().
    double columnStepForView() const;
    // Tiles being computed; 0 once everything in view has been drawn from finished tiles.
    int pendingTiles() const { return static_cast<int>(m_pending.size()); }
    int cachedTiles() const { return static_cast<int>(m_tiles.size()); }
    // Asks for the tiles of the current view that are neither cached nor pending.
    void requestVisibleTiles();
    // The grey picture of the current view at width × height, from the tiles there are now.
    SpectrogramRaster renderView(int width, int height) const;

protected:
    void paintContent(QPainter& painter) override;

private:
    struct TimeSpanKey {
        double start = 0.0;
        double end = 0.0;
        bool operator==(const TimeSpanKey&) const = default;
    };
    struct Key {
        int level = 0;
        std::int64_t index = 0;
        bool operator==(const Key& o) const { return level == o.level && index == o.index; }
    };
    friend size_t qHash(const Key& k, size_t seed) { return qHashMulti(seed, k.level, k.index); }

    void restart();
    void tileDone(Key key, int generation, const SpectrogramTile& tile);
    SpectrogramColumns columnsAt(int level) const;
    void updateTitle();

    std::shared_ptr<const WaveformPyramid> m_pyramid;
    double m_rateHz = 0.0;
    SpectrogramSettings m_settings;
    std::optional<SpectrogramGrid> m_grid;  // None without a signal or with bad settings.
    QString m_problem;
    SpectrogramTile m_shape;  // Bins and frequencies of the tiles (no columns).
    int m_generation = 0;     // Bumped on every new signal or analysis, so stale tiles drop.
    QHash<Key, SpectrogramTile> m_tiles;
    QSet<Key> m_pending;
    // The last picture, kept while the view, size, settings and tiles are the same (a cursor
    // or selection change repaints the layer without redrawing it).
    struct Picture {
        TimeSpanKey span;
        QSize size;
        SpectrogramSettings settings;
        int generation = -1;
        int tilesVersion = -1;
        QImage image;
    };
    Picture m_picture;
    int m_tilesVersion = 0;  // Bumped when a tile arrives.
    std::optional<schema::Track> m_formants;
    std::optional<schema::Track> m_pitch;
    std::optional<schema::Track> m_intensity;
    bool m_showFormants = true;
    bool m_showPitch = false;
};

}  // namespace prosodb::studio
