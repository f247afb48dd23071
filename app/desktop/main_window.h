#pragma once

#include "common/error.h"
#include "geo/anchor_import.h"

#include <QMainWindow>
#include <QMargins>
#include <QRect>
#include <QStringList>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QTabWidget;
class QTimer;

namespace sp {

class AnchorTableDock;
class Autosave;
class CheckReportDock;
class MapView;
class MissionDocument;
class ParameterDock;
class RobotMenu;
class SimulationView;
namespace help {
class HelpWindow;
}
struct CursorPosition;

/// Two views on one document, as tabs: the plan view (the map in the middle, the anchor table
/// and parameters on the left, the check report on the right) and the simulation view (tuning,
/// the robot on the map, plots, playback). The plan docks are hidden in the simulation view and
/// come back as they were. Owns nothing but widgets; the document is the model.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    enum class View { Plan = 0, Simulation = 1 };

    explicit MainWindow(MissionDocument* doc, QWidget* parent = nullptr);

    /// Opens a mission file (.json) or imports an anchor file (anything else); reports failures
    /// in a dialog unless `quiet`.
    bool openPath(const QString& path, bool quiet = false);
    /// How anchor files are imported (the CRS of easting/northing columns: `strippilot --crs`).
    void setImportOptions(const AnchorImportOptions& options) { importOptions_ = options; }
    /// Restores the dock layout and geometry from QSettings; a geometry saved on a larger screen
    /// is fitted into the screen the window opens on (fitIntoScreen).
    void restoreLayout();
    /// The window rectangle `window` (its client area) moved, and shrunk where it must be, so that
    /// it and a frame of `frame` around it lie inside `available` (a screen's available geometry).
    [[nodiscard]] static QRect fitIntoScreen(const QRect& window, const QRect& available, const QMargins& frame);
    [[nodiscard]] MapView* map() const { return map_; }
    [[nodiscard]] SimulationView* simulation() const { return simulation_; }
    [[nodiscard]] View currentView() const;
    void showView(View view);
    /// Starts the autosave to `dir` (Autosave::defaultDirectory() if empty); the app does this at
    /// start-up, tests that want it pass a temporary folder.
    void enableAutosave(const QString& dir = {});
    [[nodiscard]] Autosave* autosave() const { return autosave_; }
    /// File > Export robot mission: the export dialog (modal), which refuses failed checks unless
    /// the user overrides.
    void exportMission();
    /// Writes the plan view, the whole field fitted in with its legend and scale bar, to `path`
    /// as PNG or (by the extension .pdf) PDF, `sizePx` pixels (the PDF page: the same at 96 dpi).
    /// File > Export Map Image asks for both.
    Expected<void> writeMapImage(const QString& path, const QSize& sizePx) const;
    /// Help > Manual (F1): the manual at `section` (a heading of docs/desktop-app.md).
    void showHelp(const QString& section = {});
    [[nodiscard]] help::HelpWindow* helpWindow() const { return helpWindow_; }
    [[nodiscard]] QAction* helpAction() const { return helpAction_; }
    /// The Robot menu: the connection to a robot, upload, start and its live position.
    [[nodiscard]] RobotMenu* robotMenu() const { return robotMenu_; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void createSimulationActions(QMenu* view);
    void viewChanged(int index);
    void open();
    bool save();
    bool saveAs();
    void importAnchors();
    bool maybeSave();
    void addRecent(const QString& path);
    void updateRecentMenu();
    void updateTitle();
    void showCursor(const CursorPosition& c);
    void updatePlanStatus();
    void showError(const QString& title, const QString& text);
    void exportMapImage();
    void reportProblem();

    MissionDocument* doc_;
    MapView* map_;
    SimulationView* simulation_;
    QTabWidget* views_;
    QList<QAction*> simulationActions_;  // enabled in the simulation view only
    QList<QAction*> layerActions_;       // View > Layers, in MapView::Layer order
    QByteArray planDockState_;           // the plan docks' layout while the simulation view is shown
    AnchorTableDock* anchorDock_;
    ParameterDock* parameterDock_;
    CheckReportDock* checkDock_;
    QMenu* recentMenu_ = nullptr;
    Autosave* autosave_ = nullptr;
    RobotMenu* robotMenu_ = nullptr;
    help::HelpWindow* helpWindow_ = nullptr;
    QAction* helpAction_ = nullptr;
    QAction* labelsAction_ = nullptr;
    QAction* legendAction_ = nullptr;
    QLabel* cursorLabel_;
    QLabel* crsLabel_;
    QLabel* planLabel_;
    QProgressBar* planBusy_;  // shown while a plan has taken more than half a second
    QTimer* planBusyTimer_;
    AnchorImportOptions importOptions_;
};

}  // namespace sp
