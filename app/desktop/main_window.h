#pragma once

#include <QMainWindow>
#include <QStringList>

class QAction;
class QLabel;
class QMenu;

namespace sp {

class AnchorTableDock;
class CheckReportDock;
class MapView;
class MissionDocument;
class ParameterDock;
struct CursorPosition;

/// The plan view: the map in the middle, the anchor table and parameters on the left, the check
/// report on the right. Owns nothing but widgets; the document is the model.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(MissionDocument* doc, QWidget* parent = nullptr);

    /// Opens a mission file (.json) or imports an anchor file (anything else); reports failures
    /// in a dialog unless `quiet`.
    bool openPath(const QString& path, bool quiet = false);
    /// Restores the dock layout and geometry from QSettings.
    void restoreLayout();
    [[nodiscard]] MapView* map() const { return map_; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    void open();
    bool save();
    bool saveAs();
    void importAnchors();
    bool maybeSave();
    void addRecent(const QString& path);
    void updateRecentMenu();
    void updateTitle();
    void showCursor(const CursorPosition& c);
    void showError(const QString& title, const QString& text);

    MissionDocument* doc_;
    MapView* map_;
    AnchorTableDock* anchorDock_;
    ParameterDock* parameterDock_;
    CheckReportDock* checkDock_;
    QMenu* recentMenu_ = nullptr;
    QLabel* cursorLabel_;
    QLabel* crsLabel_;
    QLabel* planLabel_;
};

}  // namespace sp
