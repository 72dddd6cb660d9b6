// app/studio/views/layers/spectrogram_layer.h: the spectrogram, computed in tiles on the global
// thread pool for the zoom level in view and drawn as they arrive (Praat's grey scale).
#pragma once

#include <QHash>
#include <QImage>
#include <QSet>
#include <memory>

#include "app/studio/models/spectrogram_tile.h"
#include "app/studio/views/layers/layer_widget.h"

namespace prosodb::studio {

class WaveformPyramid;

class SpectrogramLayer : public LayerWidget {
    Q_OBJECT
public:
    static constexpr int kTileFrames = 256;
    static constexpr double kFinestStep = 0.00025;  // Seconds between frames at the deepest zoom.
    static constexpr double kDynamicRange = 70.0;   // dB shown below the reference.
    static constexpr double kPreEmphasis = 6.0;     // dB per octave above 1 kHz, as Praat draws.
    static constexpr double kMaxFrequencyHz = 5000.0;  // The layer's top.

    SpectrogramLayer(TimeAxis* axis, QWidget* parent = nullptr);

    void setSignal(std::shared_ptr<const WaveformPyramid> pyramid, double rateHz);
    // Wide band (5 ms window) or narrow band (30 ms); drops the tiles of the other.
    void setNarrowBand(bool narrow);
    bool narrowBand() const { return m_narrow; }

    // The frame step for the current zoom: the largest kFinestStep × 2^k not above one pixel.
    double stepForView() const;
    // Tiles being computed; 0 once everything in view has been drawn from finished tiles.
    int pendingTiles() const { return static_cast<int>(m_pending.size()); }
    int cachedTiles() const { return static_cast<int>(m_tiles.size()); }
    // Asks for the tiles of the current view that are neither cached nor pending.
    void requestVisibleTiles();

protected:
    void paintContent(QPainter& painter) override;

private:
    struct Key {
        int level = 0;
        std::int64_t index = 0;
        bool operator==(const Key& o) const { return level == o.level && index == o.index; }
    };
    friend size_t qHash(const Key& k, size_t seed) { return qHashMulti(seed, k.level, k.index); }

    int levelForView() const;
    void tileDone(Key key, int generation, const SpectrogramTile& tile);
    // Grey levels against m_referenceDb.
    QImage toImage(const SpectrogramTile& tile) const;
    static double emphasisDb(double hz);

    struct Cached {
        SpectrogramTile tile;
        QImage image;
        double imageReference = 0.0;  // The reference the image was drawn against.
    };

    std::shared_ptr<const WaveformPyramid> m_pyramid;
    double m_rateHz = 0.0;
    bool m_narrow = false;
    // The top of the grey scale: the loudest (pre-emphasised) bin of the tiles so far, as
    // Praat autoscales to the maximum; images drawn against a lower one are redrawn.
    double m_referenceDb = -200.0;
    int m_generation = 0;  // Bumped on every new signal or band, so stale tiles are dropped.
    QHash<Key, Cached> m_tiles;
    QSet<Key> m_pending;
};

}  // namespace prosodb::studio
