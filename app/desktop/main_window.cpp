#include "main_window.h"

#include "anchor_table_dock.h"
#include "app_icons.h"
#include "autosave.h"
#include "check_report_dock.h"
#include "commands.h"
#include "export_dialog.h"
#include "help.h"
#include "language.h"
#include "map_view.h"
#include "mission_document.h"
#include "parameter_dock.h"
#include "plan_wait.h"
#include "robot_menu.h"
#include "simulation_view.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDialogButtonBox>
#include <QDir>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QImage>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QStyle>
#include <QTime>
#include <QTimer>
#include <QToolBar>
#include <QScreen>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QUndoStack>

#include <algorithm>

namespace sp {

namespace {

// Room for a window manager's frame before the first show, when its size is not known, px.
constexpr int kFrameAllowancePx = 8;
constexpr int kTitleAllowancePx = 32;


QIcon themeIcon(const char* name, QStyle::StandardPixmap fallback)
{
    return QIcon::fromTheme(QString::fromLatin1(name), QApplication::style()->standardIcon(fallback));
}

constexpr int kMaxRecent = 8;

bool isMissionFile(const QString& path)
{
    return path.endsWith(QLatin1String(".strippilot.json"), Qt::CaseInsensitive)
           || path.endsWith(QLatin1String(".mission.json"), Qt::CaseInsensitive);
}

}  // namespace

MainWindow::MainWindow(MissionDocument* doc, QWidget* parent)
    : QMainWindow(parent)
    , doc_(doc)
    , map_(new MapView(doc, this))
    , simulation_(new SimulationView(doc, this))
    , views_(new QTabWidget(this))
    , anchorDock_(new AnchorTableDock(doc, this))
    , parameterDock_(new ParameterDock(doc, this))
    , checkDock_(new CheckReportDock(doc, this))
    , cursorLabel_(new QLabel)
    , crsLabel_(new QLabel)
    , planLabel_(new QLabel)
    , planBusy_(new QProgressBar)
    , planBusyTimer_(new QTimer(this))
{
    views_->setObjectName(QStringLiteral("views"));
    views_->addTab(map_, tr("Plan"));
    views_->addTab(simulation_, tr("Simulation"));
    views_->setTabToolTip(0, tr("Edit the anchors and parameters and check the path (Ctrl+1)"));
    views_->setTabToolTip(1, tr("Watch the controlled robot drive the path and tune the controller (Ctrl+2)"));
    views_->setDocumentMode(true);
    setCentralWidget(views_);
    setAcceptDrops(true);
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    for (QDockWidget* d : {static_cast<QDockWidget*>(anchorDock_), static_cast<QDockWidget*>(parameterDock_),
                           static_cast<QDockWidget*>(checkDock_)})
        d->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    addDockWidget(Qt::LeftDockWidgetArea, anchorDock_);
    addDockWidget(Qt::LeftDockWidgetArea, parameterDock_);
    addDockWidget(Qt::RightDockWidgetArea, checkDock_);
    resizeDocks({anchorDock_, checkDock_}, {430, 360}, Qt::Horizontal);
    resizeDocks({anchorDock_, parameterDock_}, {200, 600}, Qt::Vertical);

    robotMenu_ = new RobotMenu(doc_, map_, this);
    connect(robotMenu_, &RobotMenu::message, statusBar(), &QStatusBar::showMessage);
    statusBar()->addPermanentWidget(robotMenu_->statusLabel());
    planBusy_->setRange(0, 0);  // busy: a plan's length is not known in advance
    planBusy_->setMaximumWidth(120);
    planBusy_->setMaximumHeight(14);
    planBusy_->setTextVisible(false);
    planBusy_->setToolTip(tr("The path of the current edits is being planned; the map shows the previous plan faded until it is in."));
    planBusy_->hide();
    statusBar()->addPermanentWidget(planBusy_);
    statusBar()->addPermanentWidget(planLabel_);
    statusBar()->addPermanentWidget(crsLabel_);
    statusBar()->addPermanentWidget(cursorLabel_);
    // No width until the cursor is first over the map, so that status messages have the room on a
    // small screen; from then on it only grows (showCursor), so the readout does not jitter.

    connect(map_, &MapView::cursorMoved, this, &MainWindow::showCursor);
    connect(map_, &MapView::anchorSelected, anchorDock_, &AnchorTableDock::selectAnchor);
    connect(anchorDock_, &AnchorTableDock::anchorSelected, map_, &MapView::selectAnchor);
    connect(checkDock_, &CheckReportDock::findingActivated, map_, [this](const QPointF& at) { map_->zoomTo(at); });
    connect(simulation_, &SimulationView::message, this, [this](const QString& text) { statusBar()->showMessage(text, 6000); });
    connect(simulation_->map(), &MapView::cursorMoved, this, &MainWindow::showCursor);
    connect(views_, &QTabWidget::currentChanged, this, &MainWindow::viewChanged);
    for (auto* source : {static_cast<QObject*>(map_), static_cast<QObject*>(anchorDock_), static_cast<QObject*>(parameterDock_)})
        connect(source, SIGNAL(message(QString)), statusBar(), SLOT(showMessage(QString)));
    connect(doc_, &MissionDocument::dirtyChanged, this, &MainWindow::updateTitle);
    connect(doc_, &MissionDocument::filePathChanged, this, &MainWindow::updateTitle);
    connect(doc_, &MissionDocument::stateChanged, this, [this] { crsLabel_->setText(doc_->crsDisplayName()); });
    connect(doc_, &MissionDocument::planChanged, this, &MainWindow::updatePlanStatus);
    // Planning runs off the GUI thread; one that takes more than half a second gets the busy bar.
    planBusyTimer_->setSingleShot(true);
    planBusyTimer_->setInterval(500);
    connect(planBusyTimer_, &QTimer::timeout, this, &MainWindow::updatePlanStatus);
    connect(doc_, &MissionDocument::planningChanged, this, [this](bool planning) {
        if (planning)
            planBusyTimer_->start();
        else
            planBusyTimer_->stop();
        updatePlanStatus();
    });

    // F1 on a widget opens the manual at the section about it (help.h).
    help::setSection(map_, QStringLiteral("The map"));
    help::setSection(anchorDock_, QStringLiteral("Editing a whole farm"));
    help::setSection(parameterDock_, QStringLiteral("Planning settings"));
    help::setSection(checkDock_, QStringLiteral("The check report"));
    help::setSection(simulation_, QStringLiteral("The simulation view"));
    connect(statusBar(), &QStatusBar::messageChanged, this, [](const QString& text) {
        if (!text.isEmpty())
            help::appendLog(QStringLiteral("status ") + text);
    });

    createActions();
    updateTitle();
    crsLabel_->setText(doc_->crsDisplayName());
    updatePlanStatus();
    statusBar()->showMessage(tr("Drag an anchor to move it; Ctrl+click adds one; the wheel zooms."), 8000);
}

void MainWindow::createActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* openAct = file->addAction(themeIcon("document-open", QStyle::SP_DialogOpenButton), tr("&Open..."), this, &MainWindow::open);
    openAct->setShortcut(QKeySequence::Open);
    openAct->setStatusTip(tr("Open a StripPilot mission file"));
    QAction* saveAct = file->addAction(themeIcon("document-save", QStyle::SP_DialogSaveButton), tr("&Save"), this, &MainWindow::save);
    saveAct->setShortcut(QKeySequence::Save);
    QAction* saveAsAct = file->addAction(themeIcon("document-save-as", QStyle::SP_DialogSaveButton), tr("Save &As..."), this, &MainWindow::saveAs);
    saveAsAct->setShortcut(QKeySequence::SaveAs);
    QAction* exportAct = file->addAction(themeIcon("document-send", QStyle::SP_DriveNetIcon), tr("&Export Robot Mission..."),
                                         this, &MainWindow::exportMission);
    exportAct->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    exportAct->setStatusTip(tr("Write the mission JSON and the trajectory CSV for the robot, after the path checks"));
    file->addSeparator();
    file->addAction(icons::themed("image-x-generic", style()->standardIcon(QStyle::SP_FileDialogContentsView)),
                    tr("Export &Map Image..."), this, &MainWindow::exportMapImage);
    QAction* importAct = file->addAction(icons::themed("document-import", icons::importAnchors()), tr("&Import anchors..."), this,
                                         &MainWindow::importAnchors);
    importAct->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    importAct->setStatusTip(tr("Replace the anchors with those of a CSV, GeoJSON, GPX or KML survey file"));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    updateRecentMenu();
    QAction* demoAct = file->addAction(tr("Open &Demo Field"), this, [this] {
        if (!maybeSave())
            return;
        if (auto ok = doc_->loadDemo(); !ok)
            showError(tr("Demo"), ok.error().toString());
        map_->fitToField();
    });
    demoAct->setStatusTip(tr("The four surveyed anchors of the paper's experiment field"));
    file->addSeparator();
    file->addMenu(createLanguageMenu(this));
    file->addSeparator();
    QAction* quitAct = file->addAction(themeIcon("application-exit", QStyle::SP_DialogCloseButton), tr("&Quit"), this, &QWidget::close);
    quitAct->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(themeIcon("edit-undo", QStyle::SP_ArrowBack));
    QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
    // The platform's redo keys, and Ctrl+Shift+Z and Ctrl+Y where it lacks them, each once: a key
    // listed twice (QKeySequence::Redo already holds Ctrl+Shift+Z here) or owned by two actions is
    // an ambiguous shortcut, and Qt then ignores the key.
    QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
    for (const QKeySequence& k : {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)})
        if (!redoKeys.contains(k))
            redoKeys << k;
    redo->setShortcuts(redoKeys);
    redo->setIcon(themeIcon("edit-redo", QStyle::SP_ArrowForward));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* addMode = edit->addAction(icons::addAnchor(), tr("&Add Anchors by Clicking"));
    addMode->setCheckable(true);
    addMode->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    addMode->setStatusTip(tr("Each click on the map adds an anchor (Ctrl+click does so at any time)"));
    connect(addMode, &QAction::toggled, map_, &MapView::setAddMode);
    QAction* measure = edit->addAction(icons::measure(), tr("&Measure Distance and Area"));
    measure->setCheckable(true);
    measure->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
    measure->setStatusTip(tr("Each click on the map adds a point; the map shows the length in metres and, from three "
                             "points, the area in square metres. Esc starts again."));
    connect(measure, &QAction::toggled, map_, &MapView::setMeasureMode);
    connect(measure, &QAction::toggled, this, [addMode](bool on) {
        if (on)
            addMode->setChecked(false);
    });
    connect(addMode, &QAction::toggled, this, [measure](bool on) {
        if (on)
            measure->setChecked(false);
    });
    QAction* del = edit->addAction(themeIcon("edit-delete", QStyle::SP_TrashIcon), tr("&Delete Anchor"), this, [this] {
        const int i = map_->selectedAnchor();
        if (i < 0) {
            statusBar()->showMessage(tr("Select an anchor on the map or in the table first."), 5000);
            return;
        }
        map_->selectAnchor(-1);
        if (auto ok = commands::deleteAnchor(*doc_, i); !ok)
            statusBar()->showMessage(ok.error().toString(), 8000);
    });
    del->setShortcut(QKeySequence::Delete);
    del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    map_->addAction(del);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* fit = view->addAction(icons::themed("zoom-fit-best", icons::fitToField()), tr("&Fit to Field"), map_, &MapView::fitToField);
    fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    view->addAction(tr("Zoom &In"), map_, [this] { map_->scale(1.25, 1.25); })->setShortcut(QKeySequence::ZoomIn);
    view->addAction(tr("Zoom &Out"), map_, [this] { map_->scale(0.8, 0.8); })->setShortcut(QKeySequence::ZoomOut);
    view->addSeparator();
    QMenu* layers = view->addMenu(tr("&Layers"));
    for (int i = 0; i < MapView::kLayerCount; ++i) {
        const auto layer = static_cast<MapView::Layer>(i);
        QAction* a = layers->addAction(map_->layerName(layer));
        a->setCheckable(true);
        a->setChecked(map_->isLayerVisible(layer));
        // Each view's map keeps its own layers; the menu shows and switches the current one's.
        connect(a, &QAction::toggled, this, [this, layer](bool on) {
            (currentView() == View::Simulation ? simulation_->map() : map_)->setLayerVisible(layer, on);
        });
        layerActions_.push_back(a);
    }
    // Not layers, but what the map draws over them: names beside markers, and the legend.
    layers->addSeparator();
    labelsAction_ = layers->addAction(tr("La&bels"));
    labelsAction_->setCheckable(true);
    labelsAction_->setChecked(true);
    labelsAction_->setStatusTip(tr("The anchors' and generated points' names beside their markers"));
    connect(labelsAction_, &QAction::toggled, this, [this](bool on) {
        (currentView() == View::Simulation ? simulation_->map() : map_)->setLabelsVisible(on);
    });
    legendAction_ = layers->addAction(tr("Le&gend"));
    legendAction_->setCheckable(true);
    legendAction_->setChecked(true);
    legendAction_->setStatusTip(tr("The legend; a click on it collapses it to one line, another opens it"));
    connect(legendAction_, &QAction::toggled, this, [this](bool on) {
        (currentView() == View::Simulation ? simulation_->map() : map_)->setLegendVisible(on);
    });
    view->addSeparator();
    view->addAction(anchorDock_->toggleViewAction());
    view->addAction(parameterDock_->toggleViewAction());
    view->addAction(checkDock_->toggleViewAction());
    createSimulationActions(view);
    menuBar()->addMenu(robotMenu_->menu());

    QMenu* helpMenu = menuBar()->addMenu(tr("&Help"));
    helpAction_ = helpMenu->addAction(icons::themed("help-contents", style()->standardIcon(QStyle::SP_DialogHelpButton)),
                                      tr("StripPilot &Manual"), this,
                                      [this] { showHelp(help::sectionOf(QApplication::focusWidget())); });
    helpAction_->setShortcut(QKeySequence::HelpContents);
    helpAction_->setToolTip(tr("The manual, at the section about the part of the window you are in (F1)"));
    helpMenu->addAction(icons::themed("tools-report-bug", style()->standardIcon(QStyle::SP_MessageBoxWarning)),
                        tr("&Report a Problem…"), this, &MainWindow::reportProblem);
    helpMenu->addSeparator();
    helpMenu->addAction(icons::themed("help-about", style()->standardIcon(QStyle::SP_MessageBoxInformation)),
                        tr("&About StripPilot"), this,
                        [this] { QMessageBox::about(this, tr("About StripPilot"), help::aboutText()); });

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->addAction(openAct);
    tools->addAction(saveAct);
    tools->addAction(importAct);
    tools->addSeparator();
    tools->addAction(undo);
    tools->addAction(redo);
    tools->addSeparator();
    tools->addAction(addMode);
    tools->addAction(measure);
    tools->addAction(fit);
}

void MainWindow::createSimulationActions(QMenu* view)
{
    view->addSeparator();
    auto* group = new QActionGroup(this);
    QAction* planView = view->addAction(tr("&Plan View"), this, [this] { showView(View::Plan); });
    planView->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
    planView->setStatusTip(tr("The map with the anchors, the parameters and the path checks"));
    QAction* simView = view->addAction(tr("&Simulation View"), this, [this] { showView(View::Simulation); });
    simView->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
    simView->setStatusTip(tr("The controlled robot on the path, the plots, the metrics and the tuning"));
    for (QAction* a : {planView, simView}) {
        a->setCheckable(true);
        group->addAction(a);
    }
    planView->setChecked(true);
    connect(views_, &QTabWidget::currentChanged, this, [planView, simView](int i) {
        (i == 0 ? planView : simView)->setChecked(true);
    });

    QMenu* sim = menuBar()->addMenu(tr("&Simulation"));
    QAction* play = sim->addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("&Run / Pause"), simulation_, &SimulationView::togglePlay);
    play->setShortcut(QKeySequence(Qt::Key_Space));
    play->setStatusTip(tr("Play or pause the simulated run"));
    QAction* step = sim->addAction(style()->standardIcon(QStyle::SP_MediaSeekForward), tr("S&tep"), simulation_, &SimulationView::step);
    step->setShortcut(QKeySequence(Qt::Key_Period));
    step->setStatusTip(tr("Forward one second of run time"));
    QAction* restart = sim->addAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), tr("R&estart"), simulation_,
                                      &SimulationView::restart);
    restart->setShortcut(QKeySequence(Qt::Key_Home));
    restart->setStatusTip(tr("Back to the start of the run and play"));
    QAction* follow = sim->addAction(tr("&Follow Robot"));
    follow->setCheckable(true);
    follow->setShortcut(QKeySequence(Qt::Key_F));
    follow->setStatusTip(tr("Keep the robot in the middle of the simulation map"));
    connect(follow, &QAction::toggled, simulation_, &SimulationView::setFollowRobot);
    connect(simulation_, &SimulationView::followRobotChanged, follow, &QAction::setChecked);
    simulationActions_ = {play, step, restart, follow};
    for (QAction* a : simulationActions_) {
        // Only in the simulation view, so that Space and the letters keep their meaning elsewhere.
        a->setEnabled(false);
    }
}

MainWindow::View MainWindow::currentView() const
{
    return views_->currentIndex() == 1 ? View::Simulation : View::Plan;
}

void MainWindow::showView(View view)
{
    views_->setCurrentIndex(static_cast<int>(view));
}

void MainWindow::viewChanged(int index)
{
    const bool sim = index == static_cast<int>(View::Simulation);
    QDockWidget* docks[] = {anchorDock_, parameterDock_, checkDock_};
    if (sim) {
        // The simulation view has its own panels; the plan docks come back as they were.
        planDockState_ = saveState();
        for (QDockWidget* d : docks)
            d->hide();
        simulation_->setFocus();
    } else {
        simulation_->pause();
        if (!planDockState_.isEmpty())
            restoreState(planDockState_);
        map_->setFocus();
    }
    for (QAction* a : simulationActions_)
        a->setEnabled(sim);
    const MapView* shown = sim ? simulation_->map() : map_;
    for (QAction* a : {labelsAction_, legendAction_}) {
        const QSignalBlocker block(a);
        a->setChecked(a == labelsAction_ ? shown->labelsVisible() : shown->legendVisible());
    }
    for (int i = 0; i < layerActions_.size(); ++i) {
        const QSignalBlocker block(layerActions_[i]);
        layerActions_[i]->setChecked(shown->isLayerVisible(static_cast<MapView::Layer>(i)));
    }
}

QRect MainWindow::fitIntoScreen(const QRect& window, const QRect& available, const QMargins& frame)
{
    const QRect inner = available.marginsRemoved(frame);
    if (inner.isEmpty())
        return window;
    QRect r = window;
    r.setWidth(std::min(r.width(), inner.width()));
    r.setHeight(std::min(r.height(), inner.height()));
    r.moveLeft(std::clamp(r.left(), inner.left(), inner.right() - r.width() + 1));
    r.moveTop(std::clamp(r.top(), inner.top(), inner.bottom() - r.height() + 1));
    return r;
}

void MainWindow::restoreLayout()
{
    QSettings s;
    if (!restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray())) {
        const QRect screen = QGuiApplication::primaryScreen() ? QGuiApplication::primaryScreen()->availableGeometry() : QRect(0, 0, 1600, 1000);
        resize(std::min(1600, screen.width() * 9 / 10), std::min(1000, screen.height() * 9 / 10));
    } else if (!isMaximized() && !isFullScreen()) {
        // Saved on a larger screen (issue 11: 1600 x 1000 restored on 1280 x 800 put the checks
        // dock and the status bar off-screen): into the screen it opens on, with room for the
        // window manager's frame (before the first show the frame is not known yet).
        QScreen* screen = QGuiApplication::screenAt(geometry().center());
        if (!screen)
            screen = QGuiApplication::primaryScreen();
        if (screen) {
            const QMargins frame = frameGeometry() != geometry()
                                       ? QMargins(geometry().left() - frameGeometry().left(), geometry().top() - frameGeometry().top(),
                                                  frameGeometry().right() - geometry().right(),
                                                  frameGeometry().bottom() - geometry().bottom())
                                       : QMargins(kFrameAllowancePx, kTitleAllowancePx, kFrameAllowancePx, kFrameAllowancePx);
            const QRect fitted = fitIntoScreen(geometry(), screen->availableGeometry(), frame);
            if (fitted != geometry())
                setGeometry(fitted);
        }
    }
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::updateTitle()
{
    const QString name = doc_->filePath().isEmpty() ? tr("Untitled mission") : QFileInfo(doc_->filePath()).fileName();
    setWindowTitle(tr("%1[*] — StripPilot").arg(name));
    setWindowModified(doc_->isDirty());
}

void MainWindow::showCursor(const CursorPosition& c)
{
    QString text = tr("x %1 m, y %2 m | E %3 m, N %4 m")
                       .arg(c.local.x(), 0, 'f', 2)
                       .arg(c.local.y(), 0, 'f', 2)
                       .arg(c.projected.easting, 0, 'f', 2)
                       .arg(c.projected.northing, 0, 'f', 2);
    if (c.geodetic)
        text += tr(" | lat %1°, lon %2°").arg(c.geodetic->latDeg, 0, 'f', 8).arg(c.geodetic->lonDeg, 0, 'f', 8);
    cursorLabel_->setText(text);
    cursorLabel_->setMinimumWidth(std::max(cursorLabel_->minimumWidth(), cursorLabel_->sizeHint().width()));
}

void MainWindow::updatePlanStatus()
{
    const bool slow = !doc_->planIsCurrent() && !planBusyTimer_->isActive();
    planBusy_->setVisible(slow);
    if (slow)
        planLabel_->setText(tr("planning…"));
    else if (!doc_->planIsCurrent())
        return;  // a quick plan: the label keeps the last verdict until the new one is in
    else if (doc_->planError())
        planLabel_->setText(tr("<b style='color:#c00000'>not planned</b>"));
    else if (const Mission* m = doc_->mission())
        planLabel_->setText(m->report.hasErrors() ? tr("<b style='color:#c00000'>checks failed</b>") : tr("checks passed"));
}

void MainWindow::showError(const QString& title, const QString& text)
{
    statusBar()->showMessage(text, 10000);
    QMessageBox::warning(this, title, text);
}

bool MainWindow::openPath(const QString& path, bool quiet)
{
    Expected<void> result = isMissionFile(path) || path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)
                                ? doc_->open(path)
                                : doc_->importAnchors(path, importOptions_);
    // A .json that is not a mission may be GeoJSON anchors.
    if (!result && !isMissionFile(path) && path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) {
        if (auto imported = doc_->importAnchors(path, importOptions_))
            result = imported;
    }
    if (!result) {
        if (quiet)
            statusBar()->showMessage(result.error().toString(), 10000);
        else
            showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), result.error().toString());
        return false;
    }
    if (!doc_->filePath().isEmpty())
        addRecent(doc_->filePath());
    map_->fitToField();
    statusBar()->showMessage(tr("Opened %1: %2 anchors.").arg(QFileInfo(path).fileName()).arg(doc_->anchors().anchors.size()), 6000);
    return true;
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Mission"), QString(),
                                                      tr("StripPilot missions (*.json);;All files (*)"));
    if (!path.isEmpty())
        openPath(path);
}

bool MainWindow::save()
{
    if (doc_->filePath().isEmpty())
        return saveAs();
    if (!waitForCurrentPlan(*doc_, this, tr("saving")))
        return false;
    if (auto ok = doc_->save(); !ok) {
        showError(tr("Save"), ok.error().toString());
        return false;
    }
    addRecent(doc_->filePath());
    statusBar()->showMessage(tr("Saved %1.").arg(doc_->filePath()), 5000);
    return true;
}

bool MainWindow::saveAs()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save Mission As"), doc_->filePath(),
                                                tr("StripPilot missions (*.strippilot.json)"));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive))
        path += QStringLiteral(".strippilot.json");
    if (!waitForCurrentPlan(*doc_, this, tr("saving")))
        return false;
    if (auto ok = doc_->saveAs(path); !ok) {
        showError(tr("Save"), ok.error().toString());
        return false;
    }
    addRecent(path);
    statusBar()->showMessage(tr("Saved %1.").arg(path), 5000);
    return true;
}

void MainWindow::importAnchors()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Anchors"), QString(),
                                                      tr("Survey files (*.csv *.geojson *.json *.gpx *.kml);;All files (*)"));
    if (path.isEmpty())
        return;
    if (auto ok = doc_->importAnchors(path, importOptions_); !ok) {
        showError(tr("Import anchors"), ok.error().toString());
        return;
    }
    map_->fitToField();
    statusBar()->showMessage(tr("Imported %1 anchors from %2.").arg(doc_->anchors().anchors.size()).arg(QFileInfo(path).fileName()), 6000);
}

bool MainWindow::maybeSave()
{
    if (!doc_->isDirty())
        return true;
    const auto answer = QMessageBox::warning(this, tr("Unsaved changes"),
                                             tr("The mission has unsaved changes. Save them first?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::addRecent(const QString& path)
{
    QSettings s;
    QStringList recent = s.value(QStringLiteral("recentFiles")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    s.setValue(QStringLiteral("recentFiles"), recent);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    recentMenu_->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& path : recent) {
        recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave())
                openPath(path);
        })->setStatusTip(path);
    }
    recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::enableAutosave(const QString& dir)
{
    if (autosave_)
        return;
    autosave_ = new Autosave(doc_, dir, this);
    connect(autosave_, &Autosave::autosaved, this, [this] {
        statusBar()->showMessage(tr("Autosaved unsaved changes for recovery at %1.")
                                     .arg(QLocale().toString(QTime::currentTime(), QLocale::ShortFormat)),
                                 4000);
    });
    connect(autosave_, &Autosave::failed, this, [this](const QString& text) { statusBar()->showMessage(text, 10000); });
}

void MainWindow::exportMission()
{
    // The dialog checks and writes the plan of what the map shows, not one of an earlier edit.
    if (!waitForCurrentPlan(*doc_, this, tr("exporting")))
        return;
    ExportDialog dialog(doc_, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    QStringList names;
    for (const QString& path : dialog.writtenFiles())
        names << QDir::toNativeSeparators(path);
    statusBar()->showMessage(tr("Exported the robot mission: wrote %1.").arg(QLocale().createSeparatedList(names)), 10000);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (autosave_)
        autosave_->discard();  // closed on purpose: nothing to recover
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    // The plan docks are hidden in the simulation view: keep their plan layout.
    s.setValue(QStringLiteral("window/state"), currentView() == View::Simulation && !planDockState_.isEmpty() ? planDockState_ : saveState());
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() && event->mimeData()->urls().first().isLocalFile())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QString path = event->mimeData()->urls().first().toLocalFile();
    event->acceptProposedAction();
    if (maybeSave())
        openPath(path);
}

void MainWindow::showHelp(const QString& section)
{
    if (!helpWindow_)
        helpWindow_ = new help::HelpWindow(this);
    helpWindow_->showSection(section);
}

void MainWindow::reportProblem()
{
    const QStringList lines = help::recentLog(50);
    const QString report = help::problemReport(lines);
    QApplication::clipboard()->setText(report);
    QMessageBox box(QMessageBox::Information, tr("Report a problem"),
                    tr("The version, the platform and the last %n log line(s) are on the clipboard. Paste them into "
                       "your report, with what you did, what you expected and what happened.",
                       nullptr, static_cast<int>(lines.size())),
                    QMessageBox::Ok, this);
    box.setDetailedText(report);
    box.exec();
}

Expected<void> MainWindow::writeMapImage(const QString& path, const QSize& sizePx) const
{
    if (sizePx.width() < 16 || sizePx.height() < 16 || sizePx.width() > 20000 || sizePx.height() > 20000)
        return fail(Error::Kind::Invalid, tr("The image must be 16 to 20000 pixels wide and high; %1 x %2 was asked for.")
                                              .arg(sizePx.width())
                                              .arg(sizePx.height()));
    const bool pdf = QFileInfo(path).suffix().compare(QLatin1String("pdf"), Qt::CaseInsensitive) == 0;
    // A second view of the document at the size asked for, with the layers shown as in the plan
    // view, the whole field fitted in: what a report or a print needs, whatever the screen shows.
    MapView view(doc_);
    view.setAttribute(Qt::WA_DontShowOnScreen);
    view.setFrameShape(QFrame::NoFrame);
    view.setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view.setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    for (int l = 0; l < MapView::kLayerCount; ++l)
        view.setLayerVisible(static_cast<MapView::Layer>(l), map_->isLayerVisible(static_cast<MapView::Layer>(l)));
    view.resize(sizePx);
    view.show();
    QCoreApplication::sendPostedEvents(&view);
    view.fitToField();
    if (pdf) {
        QPdfWriter writer(path);
        writer.setCreator(QStringLiteral("StripPilot"));
        writer.setTitle(QFileInfo(path).completeBaseName());
        writer.setResolution(96);  // one pixel of the view is one PDF pixel at 96 dpi: the sizes carry over
        writer.setPageSize(QPageSize(QSizeF(sizePx) * 72.0 / 96.0, QPageSize::Point));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        QPainter painter;
        if (!painter.begin(&writer))
            return fail(Error::Kind::Io, tr("Cannot write the PDF."), path);
        view.viewport()->render(&painter);
        if (!painter.end())
            return fail(Error::Kind::Io, tr("Writing the PDF failed."), path);
        return {};
    }
    QImage image(sizePx, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        view.viewport()->render(&painter);
    }
    if (!image.save(path, "PNG"))
        return fail(Error::Kind::Io, tr("Cannot write the image (is the folder writable?)."), path);
    return {};
}

void MainWindow::exportMapImage()
{
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("mapImage/dir"), QDir::homePath()).toString();
    QString path = QFileDialog::getSaveFileName(this, tr("Export Map Image"), dir + QStringLiteral("/plan.png"),
                                                tr("PNG image (*.png);;PDF document (*.pdf)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".png");
    QDialog ask(this);
    ask.setWindowTitle(tr("Map image size"));
    auto* form = new QFormLayout(&ask);
    auto* width = new QSpinBox(&ask);
    auto* height = new QSpinBox(&ask);
    for (QSpinBox* b : {width, height}) {
        b->setRange(16, 20000);
        b->setSuffix(tr(" px"));
    }
    width->setValue(settings.value(QStringLiteral("mapImage/width"), 1600).toInt());
    height->setValue(settings.value(QStringLiteral("mapImage/height"), 1000).toInt());
    form->addRow(tr("Width"), width);
    form->addRow(tr("Height"), height);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &ask);
    connect(buttons, &QDialogButtonBox::accepted, &ask, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &ask, &QDialog::reject);
    form->addRow(buttons);
    if (ask.exec() != QDialog::Accepted)
        return;
    settings.setValue(QStringLiteral("mapImage/dir"), QFileInfo(path).absolutePath());
    settings.setValue(QStringLiteral("mapImage/width"), width->value());
    settings.setValue(QStringLiteral("mapImage/height"), height->value());
    if (auto ok = writeMapImage(path, QSize(width->value(), height->value())); !ok)
        showError(tr("Export Map Image"), ok.error().toString());
    else
        statusBar()->showMessage(tr("Wrote the map image %1 (%2 x %3 px).").arg(QDir::toNativeSeparators(path)).arg(width->value()).arg(height->value()),
                                 8000);
}

}  // namespace sp
