<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW">
<context>
    <name>QObject</name>
    <message>
        <location filename="../widgets/docks/check_report_dock.cpp" line="+28"/>
        <location filename="../widgets/map/map_decorations.cpp" line="+20"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>none</source>
        <translation>無</translation>
    </message>
    <message>
        <location filename="../widgets/document/mission_document.cpp" line="+28"/>
        <source>The mission has no anchors and no CRS, so there is no map frame to show it in.</source>
        <translation>任務沒有測量點也沒有座標參考系統，因此沒有可顯示它的地圖座標框架。</translation>
    </message>
    <message>
        <location filename="../widgets/map/map_decorations.cpp" line="-2"/>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/desktop/main.cpp" line="+46"/>
        <source>Mission planner for a four-wheel-steered strip-farming robot.</source>
        <translation>四輪轉向畦作農業機器人的任務規劃程式。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Render the main window on the demo (or on the file given) to the PNG &lt;file&gt; and exit.</source>
        <translation>將主視窗以示範田區（或所給的檔案）繪製成 PNG 檔 &lt;file&gt; 後結束。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>View to show: plan or simulation.</source>
        <translation>要顯示的畫面：plan（規劃）或 simulation（模擬）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Interface language, e.g. zh_TW.</source>
        <translation>介面語言，例如 zh_TW。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Screenshot size in pixels, WIDTHxHEIGHT.</source>
        <translation>截圖尺寸（像素），格式為 寬x高。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Path style of the demo: paper-spline or straight-rows.</source>
        <translation>示範田區的路徑樣式：paper-spline 或 straight-rows。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>CRS of the easting/northing columns of an anchor CSV file, e.g. EPSG:3826.</source>
        <translation>測量點 CSV 檔中東距／北距欄位的座標參考系統，例如 EPSG:3826。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reopen the mission a restart left in &lt;file&gt;, then delete it.</source>
        <translation>重新開啟重新啟動時留在 &lt;file&gt; 中的任務，然後刪除該檔。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The file the resumed mission belongs to.</source>
        <translation>恢復的任務所屬的檔案。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The resumed mission has unsaved changes.</source>
        <translation>恢復的任務有尚未儲存的變更。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Mission or anchor file to open.</source>
        <translation>要開啟的任務檔或測量點檔。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No %1 translation is installed; the interface stays in English.
</source>
        <translation>未安裝 %1 的翻譯；介面維持英文。
</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Unknown view &quot;%1&quot;; use plan or simulation.
</source>
        <translation>不明的畫面「%1」；請使用 plan 或 simulation。
</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>The mission of the restart could not be reopened: %1
</source>
        <translation>無法重新開啟重新啟動前的任務：%1
</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The embedded demo could not be planned: %1
</source>
        <translation>內建示範田區無法規劃：%1
</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Unknown path style &quot;%1&quot;; use %2.
</source>
        <translation>未知的路徑樣式「%1」；請使用 %2。
</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>restarting</source>
        <translation>重新啟動</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+8"/>
        <source>Restart</source>
        <translation>重新啟動</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>StripPilot could not be started again (%1); the language applies at the next start.</source>
        <translation>無法再次啟動 StripPilot（%1）；語言將在下次啟動時套用。</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>The screenshot size &quot;%1&quot; is not WIDTHxHEIGHT of at least 200x200 pixels.
</source>
        <translation>截圖尺寸「%1」不是至少 200x200 像素的 寬x高 格式。
</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not open %1 for the screenshot: %2
</source>
        <translation>無法開啟 %1 以儲存螢幕截圖：%2
</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>The demo could not be simulated: %1
</source>
        <translation>示範田區無法模擬：%1
</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Demo field: %1 s simulated in %2 ms.</source>
        <translation>示範田區：已模擬 %1 s，耗時 %2 ms。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Demo field: %1 anchors, %2 path points.</source>
        <translation>示範田區：%1 個測量點，%2 個路徑點。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: %2 anchors, %3 path points.</source>
        <translation>%1：%2 個測量點，%3 個路徑點。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Could not write the screenshot to %1.
</source>
        <translation>無法將截圖寫入 %1。
</translation>
    </message>
</context>
<context>
    <name>sp::Anchor</name>
    <message>
        <location filename="../core/geo/anchor.cpp" line="+11"/>
        <source>RTK fixed</source>
        <translation>RTK 固定解</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RTK float</source>
        <translation>RTK 浮動解</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>DGPS</source>
        <translation>DGPS</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>single</source>
        <translation>單點定位</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
</context>
<context>
    <name>sp::AnchorImport</name>
    <message>
        <location filename="../core/geo/anchor_import.cpp" line="+345"/>
        <source>columns &quot;%1&quot; and &quot;%2&quot; both give the %3; keep only one</source>
        <translation>欄位「%1」與「%2」都提供%3；請只保留其中一個</translation>
    </message>
    <message>
        <location line="+73"/>
        <source>%1 in column &quot;%2&quot; is empty; expected %3</source>
        <translation>欄位「%2」中的%1是空的；應為%3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 &quot;%2&quot; in column &quot;%3&quot; is not a number; expected %4</source>
        <translation>欄位「%3」中的%1「%2」不是數字；應為%4</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>latitude %1%2 is outside [-90, 90] degrees</source>
        <translation>緯度 %1%2 超出 [-90, 90] 度</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>longitude %1%2 is outside [-180, 180] degrees</source>
        <translation>經度 %1%2 超出 [-180, 180] 度</translation>
    </message>
    <message>
        <location line="+198"/>
        <source>fix quality &quot;%1&quot; in column &quot;%2&quot; is not recognised; expected rtk-fixed, rtk-float, dgps or single (or the NMEA GGA numbers 4, 5, 2, 1)</source>
        <translation>欄位「%2」中的定位品質「%1」無法辨識；應為 rtk-fixed、rtk-float、dgps 或 single（或 NMEA GGA 代碼 4、5、2、1）</translation>
    </message>
    <message>
        <location line="-139"/>
        <source>could not be read as CSV; it has no table</source>
        <translation>無法以 CSV 讀取；其中沒有表格</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>has no latitude column; expected a column named %1 (any case)%2</source>
        <translation>沒有緯度欄位；應有名為 %1 的欄位（大小寫不拘）%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>, or easting (%1) and northing (%2) columns with --crs EPSG:N</source>
        <translation>，或以 --crs EPSG:N 搭配東距（%1）與北距（%2）欄位</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>has no longitude column; expected a column named %1 (any case)</source>
        <translation>沒有經度欄位；應有名為 %1 的欄位（大小寫不拘）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>has a northing column &quot;%1&quot; but no easting column; expected a column named %2 (any case)</source>
        <translation>有北距欄位「%1」但沒有東距欄位；應有名為 %2 的欄位（大小寫不拘）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>has an easting column &quot;%1&quot; but no northing column; expected a column named %2 (any case)</source>
        <translation>有東距欄位「%1」但沒有北距欄位；應有名為 %2 的欄位（大小寫不拘）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>holds easting and northing (columns &quot;%1&quot;, &quot;%2&quot;) but no CRS was given; pass --crs EPSG:N with the EPSG code of the projected CRS they are in (e.g. --crs EPSG:3826)</source>
        <translation>含有東距與北距（欄位「%1」、「%2」），但未指定座標參考系統；請以 --crs EPSG:N 指定其所屬投影座標系統的 EPSG 代碼（例如 --crs EPSG:3826）</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>decimal degrees between -90 and 90</source>
        <translation>介於 -90 與 90 之間的十進位度數</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>decimal degrees between -180 and 180</source>
        <translation>介於 -180 與 180 之間的十進位度數</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+156"/>
        <source>a height in metres</source>
        <translation>以公尺為單位的高度</translation>
    </message>
    <message>
        <location line="-155"/>
        <source>metres in %1</source>
        <translation>%1 中的公尺數</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>record %1</source>
        <translation>第 %1 筆記錄</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: record %2</source>
        <translation>%1：第 %2 筆記錄</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>latitude</source>
        <translation>緯度</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>longitude</source>
        <translation>經度</translation>
    </message>
    <message>
        <location line="+520"/>
        <source> (GPX anchors are read from waypoints, &lt;wpt&gt;, and rows drawn as lines from routes, &lt;rte&gt;; tracks are ignored)</source>
        <translation>（GPX 的測量點讀自航點 &lt;wpt&gt;，畫成線的行讀自路線 &lt;rte&gt;；航跡會被略過）</translation>
    </message>
    <message>
        <location line="-548"/>
        <location line="+1"/>
        <source> in column &quot;%1&quot;</source>
        <translation>（欄位「%1」）</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>easting</source>
        <translation>東距</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>northing</source>
        <translation>北距</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+102"/>
        <source>altitude</source>
        <translation>高度</translation>
    </message>
    <message>
        <location line="-61"/>
        <source> (converted from %1)</source>
        <translation>（由 %1 轉換）</translation>
    </message>
    <message>
        <location line="+104"/>
        <source>waypoint</source>
        <translation>航點</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>route</source>
        <translation>路線</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>placemark</source>
        <translation>地標</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>feature</source>
        <translation>圖徵</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>layer &quot;%1&quot; holds projected coordinates (%2); expected WGS-84 longitude and latitude in degrees</source>
        <translation>圖層「%1」含有投影座標（%2）；應為以度為單位的 WGS-84 經緯度</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>has coordinates that are not numbers</source>
        <translation>的座標不是數字</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>has an altitude that is not a number</source>
        <translation>的高度不是數字</translation>
    </message>
    <message>
        <location line="+77"/>
        <source>fix quality &quot;%1&quot; in %2 is not recognised; expected %3</source>
        <translation>%2 中的定位品質「%1」無法辨識；應為 %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>property &quot;%1&quot;</source>
        <translation>屬性「%1」</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>none, 2d, 3d, dgps or pps</source>
        <translation>none、2d、3d、dgps 或 pps</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rtk-fixed, rtk-float, dgps or single</source>
        <translation>rtk-fixed、rtk-float、dgps 或 single</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>has no geometry; expected a Point, or a LineString for a row drawn as a line</source>
        <translation>沒有幾何形狀；應為點（Point），或畫成線的一行所用的線（LineString）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>is a MultiLineString; a row drawn as a line must be one LineString from one end of the row to the other</source>
        <translation>是 MultiLineString；畫成線的一行必須是一條從行的一端到另一端的 LineString</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>is a %1, not a Point or a LineString; each anchor must be a single surveyed point, and a row drawn as a line one LineString between its two ends</source>
        <translation>是 %1，不是點（Point）也不是線（LineString）；每個測量點都必須是單一的測量位置，畫成線的一行則是其兩端之間的一條 LineString</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>has an empty %1; expected coordinates</source>
        <translation>的 %1 是空的；應有座標</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>is a closed LineString: its first and last vertices are the same point; a row drawn as a line runs from one end of the row to the other</source>
        <translation>是封閉的 LineString：其第一個與最後一個頂點是同一點；畫成線的一行應從行的一端延伸到另一端</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>is a LineString with fewer than two distinct vertices; a row drawn as a line needs its two ends</source>
        <translation>是不同頂點少於兩個的 LineString；畫成線的一行需要它的兩端</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>, first vertex</source>
        <translation>，第一個頂點</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>, last vertex</source>
        <translation>，最後一個頂點</translation>
    </message>
    <message>
        <location line="+197"/>
        <source>anchor name &quot;%1&quot; is used twice, here and at %2; anchor names must be unique</source>
        <translation>測量點名稱「%1」重複使用，在此處與 %2；測量點名稱不可重複</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 lies %2 mm from %3, the same point; each anchor must be a separate surveyed point more than 1 mm from the others</source>
        <translation>%1 距離 %3 只有 %2 mm，是同一個點；每個測量點都必須是與其他點相距 1 mm 以上的獨立測量位置</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>holds %1; a field needs at least 2 anchors, the two surveyed end points of a row%2</source>
        <translation>含有%1；田區至少需要 2 個測量點，也就是一行的兩個測量端點%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>no anchors</source>
        <translation>沒有測量點</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>only 1 anchor</source>
        <translation>只有 1 個測量點</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1: no anchor carries a fix quality (a fix or quality column or property, or GPX &lt;fix&gt;), so it could not be checked that they are rtk-fixed</source>
        <translation>%1：沒有任何測量點帶有定位品質（fix 或 quality 欄位或屬性，或 GPX 的 &lt;fix&gt;），因此無法確認它們是否為 rtk-fixed</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 has GPX fix &quot;none&quot; (the receiver had no fix), not rtk-fixed</source>
        <translation>%1 的 GPX 定位為「none」（接收器沒有定位），不是 rtk-fixed</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 has no fix quality, so it could not be checked to be rtk-fixed</source>
        <translation>%1 沒有定位品質，因此無法確認是否為 rtk-fixed</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 is %2, not rtk-fixed</source>
        <translation>%1 是 %2，不是 rtk-fixed</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>is empty; expected anchors as CSV, GeoJSON, GPX or KML</source>
        <translation>是空的；應為 CSV、GeoJSON、GPX 或 KML 格式的測量點</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>has an unknown format%1; expected CSV (.csv), GeoJSON (.geojson, .json), GPX (.gpx) or KML (.kml)</source>
        <translation>格式不明%1；應為 CSV（.csv）、GeoJSON（.geojson、.json）、GPX（.gpx）或 KML（.kml）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> (extension &quot;.%1&quot;)</source>
        <translation>（副檔名「.%1」）</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>could not be placed in GDAL&apos;s memory file system</source>
        <translation>無法放入 GDAL 的記憶體檔案系統</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>could not be read as %1%2</source>
        <translation>無法以 %1 讀取%2</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>does not exist; expected an anchor file (CSV, GeoJSON, GPX or KML)</source>
        <translation>不存在；應為測量點檔案（CSV、GeoJSON、GPX 或 KML）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>is a directory; expected an anchor file</source>
        <translation>是資料夾；應為測量點檔案</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>could not be opened: %1</source>
        <translation>無法開啟：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>could not be read: %1</source>
        <translation>無法讀取：%1</translation>
    </message>
</context>
<context>
    <name>sp::AnchorTableDock</name>
    <message>
        <location filename="../widgets/docks/anchor_table_dock.cpp" line="+23"/>
        <source>Anchors</source>
        <translation>測量點</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Name</source>
        <translation>名稱</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Latitude (°)</source>
        <translation>緯度 (°)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Longitude (°)</source>
        <translation>經度 (°)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>E (m)</source>
        <translation>E (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N (m)</source>
        <translation>N (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Fix</source>
        <translation>定位品質</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>WGS-84 latitude in degrees, positive north; editable</source>
        <translation>WGS-84 緯度，單位為度，北緯為正；可編輯</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>WGS-84 longitude in degrees, positive east; editable</source>
        <translation>WGS-84 經度，單位為度，東經為正；可編輯</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Easting in the mission CRS, metres</source>
        <translation>任務座標參考系統中的東座標，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Northing in the mission CRS, metres</source>
        <translation>任務座標參考系統中的北座標，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GNSS solution quality of the survey</source>
        <translation>測量時的 GNSS 定位解品質</translation>
    </message>
    <message>
        <location line="+75"/>
        <location line="+1"/>
        <source>n/a</source>
        <translation>無資料</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: surveyed as %2, not RTK fixed; its position may be decimetres off. Survey it again with an RTK fixed solution.</source>
        <translation>%1：以 %2 測量，不是 RTK 固定解；位置可能偏差數十公分。請以 RTK 固定解重新測量。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>“%1” is not a number of degrees.</source>
        <translation>「%1」不是以度為單位的數字。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Anchor %1: %2</source>
        <translation>測量點 %1：%2</translation>
    </message>
</context>
<context>
    <name>sp::Autosave</name>
    <message>
        <location filename="../app/desktop/files/autosave.cpp" line="+88"/>
        <source>Cannot create the recovery folder %1.</source>
        <translation>無法建立回復資料夾 %1。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Autosave failed: %1 (%2).</source>
        <translation>自動儲存失敗：%1（%2）。</translation>
    </message>
</context>
<context>
    <name>sp::CheckReportDock</name>
    <message>
        <location filename="../widgets/docks/check_report_dock.cpp" line="+9"/>
        <source>row off its centre line</source>
        <translation>行偏離中心線</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>turn tighter than the robot can steer</source>
        <translation>迴轉比機器人能轉向的還急</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>turn radius below r_m</source>
        <translation>迴轉半徑小於 r_m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>wheel on a bed</source>
        <translation>車輪壓到畦</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>footprint outside the headland</source>
        <translation>車體超出田頭</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>anchor not surveyed RTK fixed</source>
        <translation>測量點非以 RTK 固定解測量</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>faster than the robot may drive</source>
        <translation>比機器人容許的速度快</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>turn slower than a tenth of its row</source>
        <translation>迴轉慢於其所在行速度的十分之一</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Path checks</source>
        <translation>路徑檢查</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Click a finding to show it on the map</source>
        <translation>點選一項檢查結果，在地圖上顯示它的位置</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>The last edit is being planned; the report below is of the plan before it.</source>
        <translation>最後一次編輯正在規劃中；下方報告是其前一版規劃的結果。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The path is being planned…</source>
        <translation>正在規劃路徑…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&lt;b style=&apos;color:#c00000&apos;&gt;Not planned.&lt;/b&gt; Fix the error below or undo the last edit.</source>
        <translation>&lt;b style=&apos;color:#c00000&apos;&gt;尚未規劃。&lt;/b&gt;請修正下方的錯誤，或復原上一次的編輯。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>No mission.</source>
        <translation>沒有任務。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&lt;b style=&apos;color:#c00000&apos;&gt;Checks failed&lt;/b&gt; (errors: %1, warnings: %2).</source>
        <translation>&lt;b style=&apos;color:#c00000&apos;&gt;檢查未通過&lt;/b&gt;（錯誤：%1，警告：%2）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Checks passed&lt;/b&gt; (warnings: %1).</source>
        <translation>&lt;b&gt;檢查通過&lt;/b&gt;（警告：%1）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Path %1 s; row deviation max %2; min radius %3 (vehicle %4, r_m %5); min lane margin %6; wheels on beds %7; headland %8.</source>
        <translation>路徑 %1 s；行偏差最大 %2；最小半徑 %3（車輛 %4，r_m %5）；最小畦邊餘裕 %6；車輪壓畦 %7；田頭%8。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>clear</source>
        <translation>無越界</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>footprint outside by %1</source>
        <translation>車體超出 %1</translation>
    </message>
    <message numerus="yes">
        <location line="+24"/>
        <source>%n row(s): %1</source>
        <translation>
            <numerusform>%n 行：%1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n row(s): %1, %2 findings</source>
        <translation>
            <numerusform>%n 行：%1，%2 項檢查結果</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n finding(s): %1</source>
        <translation>
            <numerusform>%n 項檢查結果：%1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Click to show the first on the map; open the group for every row</source>
        <translation>點選以在地圖上顯示第一項；展開群組可看每一行</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Row %1: %2</source>
        <translation>第 %1 行：%2</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Row %1: %2 (and %n more)</source>
        <translation>
            <numerusform>第 %1 行：%2（另有 %n 行）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>%n planning remark(s)</source>
        <translation>
            <numerusform>%n 項規劃附註</numerusform>
        </translation>
    </message>
    <message>
        <location line="-137"/>
        <source>t = %1 s, local x %2 m, y %3 m; click to show it on the map</source>
        <translation>t = %1 s，本地 x %2 m、y %3 m；點選即可在地圖上顯示</translation>
    </message>
</context>
<context>
    <name>sp::ConnectDialog</name>
    <message>
        <location filename="../app/desktop/robot/connect_dialog.cpp" line="+31"/>
        <source>Connect to robot</source>
        <translation>連線到機器人</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>StripPilot talks to the robot in MAVLink 2 over a serial port: a USB autopilot, a USB-serial adapter or a telemetry radio.</source>
        <translation>StripPilot 透過序列埠以 MAVLink 2 與機器人通訊：USB 自動駕駛儀、USB 轉序列轉接器或數傳電臺。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The robot&apos;s serial port. Pick one the system lists, or type a path: /dev/ttyUSB0, /dev/ttyACM0, or a pseudo-terminal such as /tmp/robot (socat).</source>
        <translation>機器人的序列埠。可從系統列出的連接埠中挑選，或輸入路徑：/dev/ttyUSB0、/dev/ttyACM0，或虛擬終端機，例如 /tmp/robot（socat）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>/dev/ttyUSB0 or a path</source>
        <translation>/dev/ttyUSB0 或路徑</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>List the serial ports again (after plugging in an adapter)</source>
        <translation>重新列出序列埠（插上轉接器之後）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Port:</source>
        <translation>連接埠(&amp;P)：</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Serial speed, bits per second (baud). 57600 for SiK telemetry radios, 115200 for USB; it must match the robot&apos;s serial port setting.</source>
        <translation>序列速率，每秒位元數（鮑率）。SiK 數傳電臺用 57600，USB 用 115200；必須與機器人序列埠的設定相同。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Baud rate:</source>
        <translation>鮑率(&amp;B)：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Our MAVLink system id, 1 to 255 (ground stations usually use 255). Two ground stations on one link need different ids.</source>
        <translation>我方的 MAVLink 系統編號，1 到 255（地面站通常用 255）。同一條連線上的兩個地面站需要不同的編號。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Our &amp;system id:</source>
        <translation>我方系統編號(&amp;S)：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Connect</source>
        <translation>連線(&amp;C)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open the port and wait for the robot&apos;s heartbeat</source>
        <translation>開啟連接埠並等待機器人的心跳訊號</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>%1
manufacturer: %2
serial number: %3</source>
        <translation>%1
製造商：%2
序號：%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <source>unknown</source>
        <translation>不明</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The system lists no serial ports. Pseudo-terminals are never listed: type their path.</source>
        <translation>系統沒有列出任何序列埠。虛擬終端機不會被列出：請輸入其路徑。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n serial port(s) found. Pseudo-terminals are not listed: type their path.</source>
        <translation>
            <numerusform>找到 %n 個序列埠。虛擬終端機不會被列出：請輸入其路徑。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sp::Controller</name>
    <message>
        <location filename="../core/control/controller.cpp" line="+43"/>
        <source>The %1 (%2) must be finite and %3%4; it is %5%4.</source>
        <translation>%1（%2）必須是有限數值且%3%4；目前為 %5%4。</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Unknown controller &quot;%1&quot;; expected one of bsmc, feedforward, pure-pursuit, stanley.</source>
        <translation>不明的控制器「%1」；應為 bsmc、feedforward、pure-pursuit 或 stanley 其中之一。</translation>
    </message>
</context>
<context>
    <name>sp::Crs</name>
    <message>
        <location filename="../core/geo/crs.cpp" line="+69"/>
        <source>unknown PROJ error %1</source>
        <translation>未知的 PROJ 錯誤 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>a geographic 2D CRS (latitude and longitude in degrees)</source>
        <translation>地理 2D 座標參考系統（以度為單位的緯度與經度）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a geographic 3D CRS (latitude, longitude and height)</source>
        <translation>地理 3D 座標參考系統（緯度、經度與高度）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a geocentric CRS</source>
        <translation>地心座標參考系統</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a vertical CRS</source>
        <translation>垂直座標參考系統</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a compound CRS</source>
        <translation>複合座標參考系統</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>an engineering CRS</source>
        <translation>工程座標參考系統</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a bound CRS</source>
        <translation>附帶轉換的座標參考系統（bound CRS）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>an ellipsoid</source>
        <translation>橢球體</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a datum</source>
        <translation>大地基準</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>a coordinate operation</source>
        <translation>座標轉換作業</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>not a projected CRS</source>
        <translation>不是投影座標系統</translation>
    </message>
    <message>
        <location line="+148"/>
        <source>%1 is not a valid EPSG code; expected a positive number such as EPSG:3826</source>
        <translation>%1 不是有效的 EPSG 代碼；應為正整數，例如 EPSG:3826</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>PROJ could not create a context for %1.</source>
        <translation>PROJ 無法為 %1 建立執行環境。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>PROJ does not know EPSG:4326 (WGS 84); its database proj.db may be missing: %1</source>
        <translation>PROJ 不認得 EPSG:4326（WGS 84）；其資料庫 proj.db 可能遺失：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 is not a CRS that PROJ knows (%2); expected the EPSG code of a projected CRS such as EPSG:3826 or a UTM zone</source>
        <translation>%1 不是 PROJ 認得的座標參考系統（%2）；應為投影座標系統的 EPSG 代碼，例如 EPSG:3826 或某個 UTM 分區</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 (%2) is %3, not a projected CRS; StripPilot plans in easting and northing in metres, e.g. EPSG:3826 or a UTM zone</source>
        <translation>%1（%2）是%3，不是投影座標系統；StripPilot 以公尺為單位的東距與北距規劃，例如 EPSG:3826 或某個 UTM 分區</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>EPSG:4326 has unexpected axes (%1) in this PROJ database.</source>
        <translation>此 PROJ 資料庫中的 EPSG:4326 座標軸不如預期（%1）。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 (%2) has axes %3; StripPilot needs a projected CRS with an east and a north axis</source>
        <translation>%1（%2）的座標軸為 %3；StripPilot 需要具有東向與北向座標軸的投影座標系統</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 (%2) measures in %3; StripPilot needs a projected CRS in metres</source>
        <translation>%1（%2）的單位是 %3；StripPilot 需要以公尺為單位的投影座標系統</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>PROJ could not search operations to %1.</source>
        <translation>PROJ 無法搜尋轉換到 %1 的作業。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>PROJ has no usable operation from WGS 84 to %1 (%2); a transformation grid may be missing</source>
        <translation>PROJ 沒有可用的 WGS 84 到 %1（%2）的轉換作業；可能缺少轉換格網檔</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>WGS-84 position (latitude %1 deg, longitude %2 deg)</source>
        <translation>WGS-84 位置（緯度 %1 度，經度 %2 度）</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+22"/>
        <source> is not a finite number.</source>
        <translation>不是有限數值。</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>%1 does not transform to %2: %3</source>
        <translation>%1 無法轉換到 %2：%3</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 position (easting %2 m, northing %3 m)</source>
        <translation>%1 位置（東距 %2 m，北距 %3 m）</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 does not transform to WGS 84: %2</source>
        <translation>%1 無法轉換到 WGS 84：%2</translation>
    </message>
    <message>
        <location line="+26"/>
        <location line="+31"/>
        <source>PROJ returned a non-finite result</source>
        <translation>PROJ 傳回非有限數值的結果</translation>
    </message>
    <message>
        <location line="-28"/>
        <location line="+31"/>
        <source>Point %1 of %2: %3</source>
        <translation>第 %1 點（共 %2 點）：%3</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>&quot;%1&quot; is not an EPSG code; expected &quot;EPSG:3826&quot; or &quot;3826&quot;</source>
        <translation>「%1」不是 EPSG 代碼；應為「EPSG:3826」或「3826」</translation>
    </message>
</context>
<context>
    <name>sp::Export</name>
    <message>
        <location filename="../app/desktop/files/trajectory_csv.cpp" line="+23"/>
        <source>The trajectory sample period must be a positive number of seconds, not %1.</source>
        <translation>軌跡取樣週期必須是正的秒數，不能是 %1。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The mission has no planned path to export.</source>
        <translation>這個任務沒有可匯出的規劃路徑。</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Cannot write the trajectory: %1.</source>
        <translation>無法寫入軌跡：%1。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Writing the trajectory failed: %1.</source>
        <translation>寫入軌跡失敗：%1。</translation>
    </message>
</context>
<context>
    <name>sp::ExportDialog</name>
    <message>
        <location filename="../app/desktop/files/export_dialog.cpp" line="+62"/>
        <source>Export robot mission</source>
        <translation>匯出機器人任務</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>What the path checks found: errors first, then warnings.</source>
        <translation>路徑檢查的結果：先列錯誤，再列警告。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Export anyway: I have read the errors above and accept that the robot may drive over the crop or leave the headland.</source>
        <translation>仍要匯出：我已看過上方的錯誤，並接受機器人可能壓到作物或駛出田頭。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Only needed when a check reports an error. The exported file keeps the check report, so the override can be seen later.</source>
        <translation>只有在檢查回報錯誤時才需要。匯出的檔案會保留檢查報告，日後仍看得出曾強制匯出。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Browse…</source>
        <translation>瀏覽…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Mission file (JSON):</source>
        <translation>任務檔（JSON）：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The mission for the robot: anchors, path points, spline coefficients and check report.</source>
        <translation>給機器人的任務：測量點、路徑點、雲形曲線係數與檢查報告。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Also write the trajectory as CSV</source>
        <translation>同時將軌跡寫成 CSV</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Trajectory (CSV):</source>
        <translation>軌跡（CSV）：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The path sampled in time: t, local x/y, easting/northing, lat/lon, heading, speed, curvature.</source>
        <translation>依時間取樣的路徑：t、本地 x/y、東/北座標、緯度/經度、航向、速度、曲率。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time between trajectory samples, seconds.</source>
        <translation>軌跡取樣的時間間隔，秒。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample period:</source>
        <translation>取樣週期：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export</source>
        <translation>匯出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the files. Disabled while a check fails, unless you override.</source>
        <translation>寫出檔案。檢查未通過時停用，除非您選擇強制匯出。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>There is no planned path to export: %1</source>
        <translation>沒有可匯出的規劃路徑：%1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Error: %1</source>
        <translation>錯誤：%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At t = %1 s, local x = %2 m, y = %3 m</source>
        <translation>位於 t = %1 s，本地 x = %2 m、y = %3 m</translation>
    </message>
    <message numerus="yes">
        <location line="+12"/>
        <source>The path checks failed: %n error(s)</source>
        <translation>
            <numerusform>路徑檢查未通過：%n 個錯誤</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fix the errors in the plan (see the check report), or override below.</source>
        <translation>請修正規劃中的錯誤（見檢查報告），或在下方選擇強制匯出。</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>The path checks passed with %n warning(s).</source>
        <translation>
            <numerusform>路徑檢查通過，有 %n 個警告。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The path checks passed.</source>
        <translation>路徑檢查通過。</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Export mission file</source>
        <translation>匯出任務檔</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mission files (*.json)</source>
        <translation>任務檔 (*.json)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export trajectory</source>
        <translation>匯出軌跡</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV 檔 (*.csv)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The path checks failed; tick the override to export anyway.</source>
        <translation>路徑檢查未通過；若仍要匯出，請勾選強制匯出。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Give a file name for the mission.</source>
        <translation>請輸入任務的檔名。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The mission file and the trajectory must be different files.</source>
        <translation>任務檔與軌跡檔必須是不同的檔案。</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Replace existing files?</source>
        <translation>要取代現有的檔案嗎？</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n file(s) to export exist already and would be replaced:</source>
        <translation>
            <numerusform>有 %n 個要匯出的檔案已經存在，將被取代：</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Replace</source>
        <translation>取代</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keep</source>
        <translation>保留</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export failed</source>
        <translation>匯出失敗</translation>
    </message>
</context>
<context>
    <name>sp::Field</name>
    <message>
        <location filename="../core/field/field_model.cpp" line="+369"/>
        <source>The field has no rows: give at least one row (two anchors).</source>
        <translation>田區沒有任何行：請至少給一行（兩個測量點）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Row %1 (%2 to %3) has no finite, non-zero length.</source>
        <translation>第 %1 行（%2 到 %3）的長度不是有限的非零值。</translation>
    </message>
    <message>
        <location filename="../core/field/field_params.cpp" line="+25"/>
        <source>The %1 must be a finite length greater than 0 m; it is %2.</source>
        <translation>%1必須是大於 0 m 的有限長度；目前為 %2。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>bed width w_f</source>
        <translation>畦寬 w_f</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>furrow width w_p</source>
        <translation>溝寬 w_p</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The wheel clearance w_w must be a finite length of at least 0 m; it is %1.</source>
        <translation>車輪間隙 w_w 必須是至少 0 m 的有限長度；目前為 %1。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>headland depth w_b</source>
        <translation>田頭深度 w_b</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>planning turn radius r_m</source>
        <translation>規劃迴轉半徑 r_m</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>vehicle track w</source>
        <translation>車輛輪距 w</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>body length l</source>
        <translation>車身長度 l</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>wheelbase L</source>
        <translation>軸距 L</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The tyre width must be at least 0 m and less than the track (%1); it is %2.</source>
        <translation>輪胎寬度必須至少 0 m 且小於輪距（%1）；目前為 %2。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The steering limit must lie strictly between 0 and 90 degrees; it is %1 degrees.</source>
        <translation>轉向極限必須嚴格介於 0 與 90 度之間；目前為 %1 度。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>maximum row speed</source>
        <translation>最大行上速度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>maximum turn speed</source>
        <translation>最大迴轉速度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The %1 must be a finite speed greater than 0 m/s; it is %2 m/s.</source>
        <translation>%1必須是大於 0 m/s 的有限速度；目前為 %2 m/s。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The wheel clearance w_w = %1 m does not match the vehicle: with track w = %2 m and bed width w_f = %3 m the wheel centre lines clear the bed edges by w/2 - w_f/2 = %4 m. The path checks use the vehicle&apos;s value.</source>
        <translation>車輪間隙 w_w = %1 m 與車輛不符：輪距 w = %2 m、畦寬 w_f = %3 m 時，車輪中心線與畦邊的間隙為 w/2 - w_f/2 = %4 m。路徑檢查採用車輛的數值。</translation>
    </message>
    <message>
        <location filename="../core/field/row.cpp" line="+71"/>
        <source>A field needs at least one row, that is two anchors (its start and end point in driving order); %1 given.</source>
        <translation>田區至少需要一行，也就是兩個測量點（依行駛順序的起點與終點）；目前給了 %1 個。</translation>
    </message>
    <message>
        <location line="+9"/>
        <location filename="../core/field/row_pairing.cpp" line="+934"/>
        <source>Anchor %1 has no finite local position.</source>
        <translation>測量點 %1 沒有有限的本地座標。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Anchor %1 starts row %2 but no anchor ends it: rows need pairs of start and end points in driving order, and %3 anchors were given.</source>
        <translation>測量點 %1 是第 %2 行的起點，但沒有測量點作為它的終點：每一行都需要依行駛順序成對的起點與終點，而目前給了 %3 個測量點。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Row %1 has zero length: its end point %2 lies %3 mm from its start point %4.</source>
        <translation>第 %1 行長度為零：其終點 %2 與起點 %4 只相距 %3 mm。</translation>
    </message>
    <message>
        <location filename="../core/field/row_pairing.cpp" line="-870"/>
        <source>(unnamed)</source>
        <translation>（未命名）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+235"/>
        <source>%1 and %2 are both candidates for the end of the row starting at %3 (%4 apart): remove one of them or name them apart.</source>
        <translation>%1 與 %2 都可能是從 %3 開始那一行的終點（相距 %4）：請移除其中一個，或以名稱區分。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 has no end: no anchor lies across the field from it (every other anchor already belongs to a row, by its names or its line).</source>
        <translation>%1 沒有終點：田區對側沒有任何測量點與它相對（其他測量點都已依名稱或線屬於某一行）。</translation>
    </message>
    <message>
        <location line="+86"/>
        <source>The anchors do not fall into two headland edges: %1 to %2 (%3) and %4 to %5 (%6) are about as far apart, so it is not clear which joins the two ends of a row. Name the row ends (e.g. r3s and r3e) or list the anchors in driving order (--anchor-order driving).</source>
        <translation>測量點無法分成兩條田頭邊：%1 到 %2（%3）與 %4 到 %5（%6）的距離差不多，因此無法判斷哪一條連接一行的兩端。請為行端命名（例如 r3s 與 r3e），或依行駛順序列出測量點（--anchor-order driving）。</translation>
    </message>
    <message>
        <location line="+169"/>
        <source>at %1</source>
        <translation>位於 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>from %1 to %2</source>
        <translation>從 %1 到 %2</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>%1 and %2 are both candidates for the end of the row starting at %3 (%4 apart, where the row ends on this headland are %5 apart across the field): remove one of them or name the row ends.</source>
        <translation>%1 與 %2 都可能是從 %3 開始那一行的終點（相距 %4，而此田頭上各行端點在田區橫向相距 %5）：請移除其中一個，或為行端命名。</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>%1 has no end: no anchor lies across the field from it (the headland edge %2 has %3 anchors, the one %4 has %5).</source>
        <translation>%1 沒有終點：田區對側沒有任何測量點與它相對（田頭邊 %2 有 %3 個測量點，%4 有 %5 個）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> or </source>
        <translation> 或 </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The two headland edges hold different numbers of anchors: %1 %2, %3 %4; %5 row ends have no partner. Check the survey, or name the row ends (e.g. r3s and r3e).</source>
        <translation>兩條田頭邊上的測量點數量不同：%1 %2，%3 %4；有 %5 個行端沒有配對。請檢查測量結果，或為行端命名（例如 r3s 與 r3e）。</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>The anchors do not lie on two headland edges with the rows between them: %1 and %2, neighbours along one edge, are %3 apart, farther than the shortest row (%4 to %5, %6) is long. Name the row ends (e.g. r3s and r3e) or list the anchors in driving order (--anchor-order driving).</source>
        <translation>測量點不在兩條夾著各行的田頭邊上：同一條邊上相鄰的 %1 與 %2 相距 %3，比最短的一行（%4 到 %5，%6）還長。請為行端命名（例如 r3s 與 r3e），或依行駛順序列出測量點（--anchor-order driving）。</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>%1 comes from line feature %2, which gave %3 anchors; a row drawn as a line gives exactly two, its first and last vertex.</source>
        <translation>%1 來自線圖徵 %2，它給出 %3 個測量點；畫成線的一行恰好給出兩個：第一個與最後一個頂點。</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>%1 (%2) and %3 (%4) both name the %5 of the same row: each row end needs one anchor, and names must tell the rows apart.</source>
        <translation>%1（%2）與 %3（%4）都指名同一行的%5：每個行端只需一個測量點，且名稱必須能區分各行。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>first end</source>
        <translation>第一端</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>second end</source>
        <translation>第二端</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 (%2 -&gt; %3)</source>
        <translation>%1（%2 -&gt; %3）</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The row %1 -&gt; %2 has zero length: %2 lies %3 mm from %1.</source>
        <translation>行 %1 -&gt; %2 長度為零：%2 距 %1 僅 %3 mm。</translation>
    </message>
    <message>
        <location line="+49"/>
        <location line="+54"/>
        <source>row %1: %2 -&gt; %3</source>
        <translation>第 %1 行：%2 -&gt; %3</translation>
    </message>
    <message>
        <location line="-38"/>
        <source>Neighbouring rows %1 and %2 differ in direction by %3 degrees (at most %4 expected): check which anchors make these rows.</source>
        <translation>相鄰的第 %1 行與第 %2 行方向相差 %3 度（預期至多 %4 度）：請檢查哪些測量點組成這兩行。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Row %1 and row %2 cross each other: check which anchors make these rows.</source>
        <translation>第 %1 行與第 %2 行互相交叉：請檢查哪些測量點組成這兩行。</translation>
    </message>
</context>
<context>
    <name>sp::Help</name>
    <message>
        <location filename="../app/desktop/help.cpp" line="+160"/>
        <source>&lt;h3&gt;StripPilot %1&lt;/h3&gt;&lt;p&gt;Mission planner for a four-wheel-steered strip-farming robot.&lt;/p&gt;&lt;p&gt;Version %1, commit %2.&lt;/p&gt;&lt;p&gt;StripPilot uses these libraries, under their licences:&lt;/p&gt;</source>
        <translation>&lt;h3&gt;StripPilot %1&lt;/h3&gt;&lt;p&gt;四輪轉向條植農場機器人的任務規劃工具。&lt;/p&gt;&lt;p&gt;版本 %1，提交 %2。&lt;/p&gt;&lt;p&gt;StripPilot 使用下列程式庫，依其授權條款：&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Library</source>
        <translation>程式庫</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version</source>
        <translation>版本</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Licence</source>
        <translation>授權</translation>
    </message>
</context>
<context>
    <name>sp::Language</name>
    <message>
        <location filename="../app/desktop/language.cpp" line="+104"/>
        <source>&amp;Language</source>
        <translation>語言(&amp;L)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Use %1 for the interface from the next start</source>
        <translation>下次啟動時介面改用「%1」</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Language</source>
        <translation>語言</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The interface will be in %1 from the next start of StripPilot.</source>
        <translation>下次啟動 StripPilot 時，介面會改為「%1」。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Restart now to switch at once; the open mission, saved or not, comes along.</source>
        <translation>立即重新啟動即可馬上切換；開啟中的任務（不論是否已儲存）會一併帶過去。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Restart Now</source>
        <translation>立即重新啟動(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Later</source>
        <translation>稍後(&amp;L)</translation>
    </message>
</context>
<context>
    <name>sp::MainWindow</name>
    <message>
        <location filename="../app/desktop/main_window.cpp" line="+94"/>
        <source>Plan</source>
        <translation>規劃</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulation</source>
        <translation>模擬</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit the anchors and parameters and check the path (Ctrl+1)</source>
        <translation>編輯測量點與參數，並檢查路徑（Ctrl+1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Watch the controlled robot drive the path and tune the controller (Ctrl+2)</source>
        <translation>觀看受控機器人沿路徑行駛，並調整控制器（Ctrl+2）</translation>
    </message>
    <message>
        <location line="+379"/>
        <source>&lt;b style=&apos;color:#c00000&apos;&gt;not planned&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c00000&apos;&gt;未規劃&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&lt;b style=&apos;color:#c00000&apos;&gt;checks failed&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c00000&apos;&gt;檢查未通過&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>checks passed</source>
        <translation>檢查通過</translation>
    </message>
    <message>
        <location line="-311"/>
        <source>Drag an anchor to move it; Ctrl+click adds one; the wheel zooms.</source>
        <translation>拖曳測量點可移動它；Ctrl+點選可新增；滾輪可縮放。</translation>
    </message>
    <message>
        <location line="-49"/>
        <source>The path of the current edits is being planned; the map shows the previous plan faded until it is in.</source>
        <translation>正在規劃目前編輯的路徑；在完成之前，地圖以淡色顯示前一版規劃。</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>&amp;File</source>
        <translation>檔案(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open...</source>
        <translation>開啟(&amp;O)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open a StripPilot mission file</source>
        <translation>開啟 StripPilot 任務檔</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save</source>
        <translation>儲存(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save &amp;As...</source>
        <translation>另存新檔(&amp;A)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Export Robot Mission...</source>
        <translation>匯出機器人任務(&amp;E)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Write the mission JSON and the trajectory CSV for the robot, after the path checks</source>
        <translation>檢查路徑後，為機器人寫出任務 JSON 與軌跡 CSV</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export &amp;Map Image...</source>
        <translation>匯出地圖影像(&amp;M)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Import anchors...</source>
        <translation>匯入測量點(&amp;I)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Replace the anchors with those of a CSV, GeoJSON, GPX or KML survey file</source>
        <translation>以 CSV、GeoJSON、GPX 或 KML 測量檔中的點取代目前的測量點</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Recent</source>
        <translation>最近開啟的檔案(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Demo Field</source>
        <translation>開啟示範田區(&amp;D)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Demo</source>
        <translation>示範</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The four surveyed anchors of the paper&apos;s experiment field</source>
        <translation>論文實驗田區的四個測量點</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Quit</source>
        <translation>結束(&amp;Q)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Edit</source>
        <translation>編輯(&amp;E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Undo</source>
        <translation>復原(&amp;U)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Add Anchors by Clicking</source>
        <translation>點選新增測量點(&amp;A)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Each click on the map adds an anchor (Ctrl+click does so at any time)</source>
        <translation>每次點選地圖都會新增一個測量點（隨時都可以用 Ctrl+點選新增）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Measure Distance and Area</source>
        <translation>測量距離與面積(&amp;M)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Each click on the map adds a point; the map shows the length in metres and, from three points, the area in square metres. Esc starts again.</source>
        <translation>在地圖上每點一下就加一個點；地圖顯示長度（公尺），三點以上時也顯示面積（平方公尺）。按 Esc 重新開始。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;Delete Anchor</source>
        <translation>刪除測量點(&amp;D)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Select an anchor on the map or in the table first.</source>
        <translation>請先在地圖或表格中選取一個測量點。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;View</source>
        <translation>檢視(&amp;V)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Fit to Field</source>
        <translation>縮放至整個田區(&amp;F)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom &amp;In</source>
        <translation>放大(&amp;I)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom &amp;Out</source>
        <translation>縮小(&amp;O)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Layers</source>
        <translation>圖層(&amp;L)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>La&amp;bels</source>
        <translation>標籤(&amp;B)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The anchors&apos; and generated points&apos; names beside their markers</source>
        <translation>測量點與產生點標記旁的名稱</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Le&amp;gend</source>
        <translation>圖例(&amp;G)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The legend; a click on it collapses it to one line, another opens it</source>
        <translation>圖例；點一下收合成一行，再點一下展開</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;Help</source>
        <translation>說明(&amp;H)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>StripPilot &amp;Manual</source>
        <translation>StripPilot 使用手冊(&amp;M)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The manual, at the section about the part of the window you are in (F1)</source>
        <translation>使用手冊，開在您目前所在視窗部分的章節（F1）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Report a Problem…</source>
        <translation>回報問題(&amp;R)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;About StripPilot</source>
        <translation>關於 StripPilot(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About StripPilot</source>
        <translation>關於 StripPilot</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Main</source>
        <translation>主工具列</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>&amp;Plan View</source>
        <translation>規劃畫面(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The map with the anchors, the parameters and the path checks</source>
        <translation>含測量點、參數與路徑檢查的地圖</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Simulation View</source>
        <translation>模擬畫面(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The controlled robot on the path, the plots, the metrics and the tuning</source>
        <translation>路徑上的受控機器人、圖表、指標與調校</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Simulation</source>
        <translation>模擬(&amp;S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Run / Pause</source>
        <translation>執行／暫停(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Play or pause the simulated run</source>
        <translation>播放或暫停模擬</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S&amp;tep</source>
        <translation>單步(&amp;T)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Forward one second of run time</source>
        <translation>前進一秒的模擬時間</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>R&amp;estart</source>
        <translation>重新開始(&amp;E)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Back to the start of the run and play</source>
        <translation>回到模擬開頭並播放</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Follow Robot</source>
        <translation>跟隨機器人(&amp;F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Keep the robot in the middle of the simulation map</source>
        <translation>讓機器人保持在模擬地圖的中央</translation>
    </message>
    <message>
        <location line="+91"/>
        <source>Untitled mission</source>
        <translation>未命名任務</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1[*] — StripPilot</source>
        <translation>%1[*] — StripPilot</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>x %1 m, y %2 m | E %3 m, N %4 m</source>
        <translation>x %1 m，y %2 m | E %3 m，N %4 m</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> | lat %1°, lon %2°</source>
        <translation> | 緯度 %1°，經度 %2°</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>planning…</source>
        <translation>規劃中…</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Cannot open %1</source>
        <translation>無法開啟 %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Opened %1: %2 anchors.</source>
        <translation>已開啟 %1：%2 個測量點。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Open Mission</source>
        <translation>開啟任務</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>StripPilot missions (*.json);;All files (*)</source>
        <translation>StripPilot 任務 (*.json);;所有檔案 (*)</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+19"/>
        <source>saving</source>
        <translation>儲存</translation>
    </message>
    <message>
        <location line="-16"/>
        <location line="+19"/>
        <source>Save</source>
        <translation>儲存</translation>
    </message>
    <message>
        <location line="-15"/>
        <location line="+19"/>
        <source>Saved %1.</source>
        <translation>已儲存 %1。</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>Save Mission As</source>
        <translation>任務另存新檔</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>StripPilot missions (*.strippilot.json)</source>
        <translation>StripPilot 任務 (*.strippilot.json)</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Import Anchors</source>
        <translation>匯入測量點</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Survey files (*.csv *.geojson *.json *.gpx *.kml);;All files (*)</source>
        <translation>測量檔 (*.csv *.geojson *.json *.gpx *.kml);;所有檔案 (*)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Import anchors</source>
        <translation>匯入測量點</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Imported %1 anchors from %2.</source>
        <translation>已從 %2 匯入 %1 個測量點。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Unsaved changes</source>
        <translation>未儲存的變更</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The mission has unsaved changes. Save them first?</source>
        <translation>任務有尚未儲存的變更。要先儲存嗎？</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Autosaved unsaved changes for recovery at %1.</source>
        <translation>已於 %1 自動儲存未儲存的變更，以備回復。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>exporting</source>
        <translation>匯出</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Exported the robot mission: wrote %1.</source>
        <translation>已匯出機器人任務：寫入 %1。</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Report a problem</source>
        <translation>回報問題</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>The version, the platform and the last %n log line(s) are on the clipboard. Paste them into your report, with what you did, what you expected and what happened.</source>
        <translation>
            <numerusform>版本、平台與最後 %n 行記錄已複製到剪貼簿。請貼到您的回報中，並說明您做了什麼、預期什麼、以及實際發生了什麼。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The image must be 16 to 20000 pixels wide and high; %1 x %2 was asked for.</source>
        <translation>影像的寬與高須為 16 到 20000 像素；要求的是 %1 x %2。</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Cannot write the PDF.</source>
        <translation>無法寫入 PDF。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Writing the PDF failed.</source>
        <translation>寫入 PDF 失敗。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot write the image (is the folder writable?).</source>
        <translation>無法寫入影像（資料夾可寫入嗎？）。</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+29"/>
        <source>Export Map Image</source>
        <translation>匯出地圖影像</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>PNG image (*.png);;PDF document (*.pdf)</source>
        <translation>PNG 影像 (*.png);;PDF 文件 (*.pdf)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Map image size</source>
        <translation>地圖影像大小</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Width</source>
        <translation>寬度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Wrote the map image %1 (%2 x %3 px).</source>
        <translation>已寫入地圖影像 %1（%2 x %3 px）。</translation>
    </message>
</context>
<context>
    <name>sp::MapView</name>
    <message>
        <location filename="../widgets/map/layers/field_layers.h" line="+26"/>
        <source>Beds</source>
        <translation>畦</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Furrows</source>
        <translation>溝</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Headland boundary</source>
        <translation>田頭邊界</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/path_layer.h" line="+23"/>
        <source>Planned path</source>
        <translation>規劃路徑</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/wheel_tracks_layer.h" line="+26"/>
        <source>Planned wheel tracks (±w/2)</source>
        <translation>規劃輪跡（±w/2）</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Four wheels (±L/2, ±w/2)</source>
        <translation>四個車輪（±L/2，±w/2）</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/generated_points_layer.h" line="+28"/>
        <source>Generated points</source>
        <translation>產生的點</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/anchors_layer.h" line="+32"/>
        <source>Surveyed anchors</source>
        <translation>測量點</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/findings_layer.h" line="+28"/>
        <source>Check errors / warnings</source>
        <translation>檢查錯誤／警告</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/sim_run_layers.h" line="+27"/>
        <source>Simulated path (faded: previous run)</source>
        <translation>模擬路徑（淡色：上一次模擬）</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Simulated wheel tracks</source>
        <translation>模擬輪跡</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Robot</source>
        <translation>機器人</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/live_robot_layer.h" line="+21"/>
        <source>Robot (live)</source>
        <translation>機器人（即時）</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/field_layers.cpp" line="+127"/>
        <source>Bed %1: %2 m long, %3 m wide</source>
        <translation>第 %1 畦：長 %2 m，寬 %3 m</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Furrow, %1 m wide</source>
        <translation>溝，寬 %1 m</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>Field boundary: headland %1 m beyond the bed ends</source>
        <translation>田區邊界：田頭延伸至畦端外 %1 m</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/path_layer.cpp" line="+50"/>
        <source>Planned path: %1 s</source>
        <translation>規劃路徑：%1 s</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/wheel_tracks_layer.cpp" line="+66"/>
        <source>Planned left wheel track (%1 m left of the path)</source>
        <translation>規劃的左輪跡（路徑左側 %1 m）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Planned right wheel track (%1 m right of the path)</source>
        <translation>規劃的右輪跡（路徑右側 %1 m）</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/sim_run_layers.cpp" line="+110"/>
        <location filename="../widgets/map/layers/wheel_tracks_layer.cpp" line="+44"/>
        <source>front-left</source>
        <translation>左前</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/map/layers/wheel_tracks_layer.cpp" line="+0"/>
        <source>front-right</source>
        <translation>右前</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/map/layers/wheel_tracks_layer.cpp" line="+0"/>
        <source>rear-left</source>
        <translation>左後</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../widgets/map/layers/wheel_tracks_layer.cpp" line="+0"/>
        <source>rear-right</source>
        <translation>右後</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/wheel_tracks_layer.cpp" line="+4"/>
        <source>Trace of the %1 wheel: %2 m along the body and %3 m sideways from the path</source>
        <translation>%1車輪的軌跡：沿車身方向 %2 m、距路徑側向 %3 m</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/generated_points_layer.cpp" line="+143"/>
        <source>%1: generated %2 point of row %3
local x %4 m, y %5 m</source>
        <translation>%1：第 %3 行產生的%2點
本地 x %4 m，y %5 m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>U-turn</source>
        <translation>迴轉</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>mid-row</source>
        <translation>行中</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/findings_layer.cpp" line="+38"/>
        <source>%1: %2
at t = %3 s, local x %4 m, y %5 m (E %6 m, N %7 m)</source>
        <translation>%1：%2
位於 t = %3 s，本地 x %4 m、y %5 m（E %6 m，N %7 m）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Error</source>
        <translation>錯誤</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Warning</source>
        <translation>警告</translation>
    </message>
    <message numerus="yes">
        <location line="+122"/>
        <source>%n findings here (%1 errors); zoom in to tell them apart:</source>
        <translation>
            <numerusform>此處有 %n 項檢查結果（%1 項錯誤）；放大以區分：</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Error: %1</source>
        <translation>錯誤：%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>… and %n more</source>
        <translation>
            <numerusform>… 另有 %n 項</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/anchors_layer.cpp" line="+189"/>
        <source>Surveyed anchor %1 (%2)
lat %3°, lon %4°
drag to move, Delete to remove</source>
        <translation>測量點 %1（%2）
緯度 %3°，經度 %4°
拖曳可移動，按 Delete 可刪除</translation>
    </message>
    <message>
        <location filename="../widgets/map/layers/sim_run_layers.cpp" line="-42"/>
        <source>Previous run: simulated path of the centre of gravity</source>
        <translation>上一次模擬：重心的模擬路徑</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Simulated path of the centre of gravity: %1 s</source>
        <translation>重心的模擬路徑：%1 s</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Simulated track of the %1 wheel</source>
        <translation>%1車輪的模擬輪跡</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>The robot, to scale (body %1 m x %2 m), at the playback time</source>
        <translation>依比例繪製的機器人（車身 %1 m x %2 m），位於播放時間點</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/map/layers/live_robot_layer.cpp" line="+67"/>
        <source>The robot where its telemetry (GLOBAL_POSITION_INT) puts it, with its heading; the trail fades over the last %n position(s), at least %1 m apart.</source>
        <translation>
            <numerusform>依遙測資料（GLOBAL_POSITION_INT）所示的機器人位置與航向；軌跡會隨最近 %n 個位置（彼此相距至少 %1 m）逐漸淡出。</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/map/tools/add_anchor_tool.cpp" line="+36"/>
        <source>Added anchor %1 at local x %2 m, y %3 m.</source>
        <translation>已在本地 x %2 m、y %3 m 新增測量點 %1。</translation>
    </message>
    <message>
        <location filename="../widgets/map/map_decorations.cpp" line="+55"/>
        <source>N</source>
        <translation>北</translation>
    </message>
    <message>
        <location filename="../widgets/map/map_view.cpp" line="+518"/>
        <source>Click to open the legend</source>
        <translation>點一下展開圖例</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Click to collapse the legend</source>
        <translation>點一下收合圖例</translation>
    </message>
    <message>
        <location line="+158"/>
        <source>Not planned: %1 The last plan that worked is shown faded; the failing part is marked in red. Undo (Ctrl+Z) or fix the edit.</source>
        <translation>未規劃：%1 以淡色顯示上一個可行的規劃；失敗的部分以紅色標示。請復原（Ctrl+Z）或修正此編輯。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not planned: %1</source>
        <translation>未規劃：%1</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, area %2 m²</source>
        <translation>%1，面積 %2 m²</translation>
    </message>
    <message>
        <location filename="../widgets/map/map_legend.cpp" line="+31"/>
        <source>Legend (%1)</source>
        <translation>圖例（%1）</translation>
    </message>
</context>
<context>
    <name>sp::MetricsTable</name>
    <message>
        <location filename="../widgets/simview/metrics_table.cpp" line="+22"/>
        <source>Cross-track RMS (cm)</source>
        <translation>橫向誤差 RMS (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Root mean square of the distance to the closest point of the path, whole run, cm</source>
        <translation>與路徑最近點距離的均方根，整段模擬，cm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cross-track max (cm)</source>
        <translation>橫向誤差最大值 (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest distance to the closest point of the path, whole run, cm</source>
        <translation>與路徑最近點的最大距離，整段模擬，cm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Min. lane margin (cm)</source>
        <translation>最小畦邊餘裕 (cm)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Closest a wheel track came to a bed edge on the rows, cm; below 0 a wheel ran onto the bed</source>
        <translation>行上輪跡最接近畦邊的距離，cm；小於 0 表示車輪壓上了畦</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Steering TV (rad/s)</source>
        <translation>轉向總變異 (rad/s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Chattering: total variation of the commanded steering angles per second, front + rear, rad/s</source>
        <translation>抖動：每秒轉向角命令的總變異量，前輪加後輪，rad/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Steering &gt; 2 Hz (%)</source>
        <translation>轉向 &gt; 2 Hz (%)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Chattering: share of the commanded steering power above 2 Hz, %</source>
        <translation>抖動：轉向命令中高於 2 Hz 的功率比例，%</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Current</source>
        <translation>本次</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Previous</source>
        <translation>上一次</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Baseline</source>
        <translation>基準</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The run with the gains and disturbances set now</source>
        <translation>以目前設定的增益與擾動所做的模擬</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The run before the last change (drawn faded)</source>
        <translation>上一次變更前的模擬（以淡色繪製）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The baseline controller with its default gains, same path and disturbances</source>
        <translation>使用預設增益的基準控制器，路徑與擾動相同</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>none</source>
        <translation>無</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Baseline: %1 with its default gains, same path and disturbances</source>
        <translation>基準：使用預設增益的 %1，路徑與擾動相同</translation>
    </message>
</context>
<context>
    <name>sp::Mission</name>
    <message>
        <location filename="../core/mission/mission.cpp" line="+67"/>
        <source>Anchor %1 (%2) was surveyed as %3, not RTK fixed: it may lie decimetres off, more than the %4 cm a wheel keeps beside its bed. Survey it again with an RTK fixed solution.</source>
        <translation>測量點 %1（%2）以 %3 測量，不是 RTK 固定解：位置可能偏差數十公分，超過車輪在畦旁保有的 %4 公分。請以 RTK 固定解重新測量。</translation>
    </message>
</context>
<context>
    <name>sp::MissionDocument</name>
    <message>
        <location filename="../widgets/document/mission_document.cpp" line="+104"/>
        <source>The mission has no file yet; choose one with Save As.</source>
        <translation>任務還沒有檔案；請用「另存新檔」選擇一個。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The mission cannot be saved while it cannot be planned: %1</source>
        <translation>任務無法規劃時不能儲存：%1</translation>
    </message>
    <message>
        <location line="+47"/>
        <location line="+10"/>
        <source>The mission has no CRS yet.</source>
        <translation>任務還沒有座標參考系統。</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>After “%1”: %2</source>
        <translation>在「%1」之後：%2</translation>
    </message>
</context>
<context>
    <name>sp::MissionFile</name>
    <message>
        <location filename="../core/mission/demo.cpp" line="+24"/>
        <source>The embedded demo resource is missing from this build.</source>
        <translation>此版本缺少內建的示範資源。</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>The embedded demo settings are not a JSON object.</source>
        <translation>內建的示範設定不是 JSON 物件。</translation>
    </message>
    <message>
        <location filename="../core/mission/mission.cpp" line="+17"/>
        <source>No anchors to plan with.</source>
        <translation>沒有可用來規劃的測量點。</translation>
    </message>
    <message>
        <location filename="../core/mission/mission_file.cpp" line="+47"/>
        <location line="+619"/>
        <source>unknown key (expected one of %1)</source>
        <translation>未知的鍵（應為 %1 其中之一）</translation>
    </message>
    <message>
        <location line="-605"/>
        <location line="+328"/>
        <source>expected a number</source>
        <translation>應為數字</translation>
    </message>
    <message>
        <location line="-327"/>
        <location line="+328"/>
        <source>expected a number of %1</source>
        <translation>應為以 %1 為單位的數字</translation>
    </message>
    <message>
        <location line="-306"/>
        <location line="+1146"/>
        <source>expected an object</source>
        <translation>應為物件</translation>
    </message>
    <message>
        <location line="-1137"/>
        <source>expected an array</source>
        <translation>應為陣列</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+305"/>
        <source>expected a string</source>
        <translation>應為字串</translation>
    </message>
    <message>
        <location line="-236"/>
        <location line="+289"/>
        <source>latitude must lie in [-90, 90] degrees</source>
        <translation>緯度必須介於 [-90, 90] 度</translation>
    </message>
    <message>
        <location line="-285"/>
        <location line="+289"/>
        <source>longitude must lie in [-180, 180] degrees</source>
        <translation>經度必須介於 [-180, 180] 度</translation>
    </message>
    <message>
        <location line="-278"/>
        <location line="+284"/>
        <source>&apos;%1&apos; is not a fix quality (expected rtk-fixed, rtk-float, dgps, single or unknown)</source>
        <translation>「%1」不是定位品質（應為 rtk-fixed、rtk-float、dgps、single 或 unknown）</translation>
    </message>
    <message>
        <location line="-100"/>
        <source>expected %1 entries, found %2</source>
        <translation>應有 %1 個項目，實際為 %2 個</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>expected a line feature&apos;s number (0, 1, ...) or -1 for a point</source>
        <translation>應為線圖徵的編號（0、1、…），點則為 -1</translation>
    </message>
    <message>
        <location line="+421"/>
        <source>expected a positive whole EPSG code</source>
        <translation>應為正整數的 EPSG 代碼</translation>
    </message>
    <message>
        <location line="-169"/>
        <location line="+210"/>
        <source>expected true or false</source>
        <translation>應為 true 或 false</translation>
    </message>
    <message>
        <location line="-286"/>
        <source>expected the section&apos;s version number</source>
        <translation>應為此區段的版本號碼</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the &quot;%1&quot; section has version %2, which this StripPilot does not read (it reads version %3)</source>
        <translation>「%1」區段的版本為 %2，此版 StripPilot 無法讀取（可讀取版本 %3）</translation>
    </message>
    <message>
        <location line="+83"/>
        <source>expected a whole number from 0 to 2^53</source>
        <translation>應為 0 到 2^53 的整數</translation>
    </message>
    <message>
        <location line="+223"/>
        <source>give either segment_time_s or row_speed_mps and turn_speed_mps, not both</source>
        <translation>請擇一給定 segment_time_s，或 row_speed_mps 與 turn_speed_mps，不可同時給定</translation>
    </message>
    <message>
        <location line="+21"/>
        <location line="+23"/>
        <source>expected one of %1, got %2</source>
        <translation>應為 %1 其中之一，實際為 %2</translation>
    </message>
    <message>
        <location line="-21"/>
        <location line="+12"/>
        <location line="+11"/>
        <source>a value that is not a string</source>
        <translation>非字串的值</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>expected &quot;geometry&quot; or &quot;driving&quot;, got %1</source>
        <translation>應為 &quot;geometry&quot; 或 &quot;driving&quot;，實際為 %1</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>cannot open the settings file: %1</source>
        <translation>無法開啟設定檔：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+169"/>
        <source>not valid JSON at byte %1: %2</source>
        <translation>第 %1 位元組處不是有效的 JSON：%2</translation>
    </message>
    <message>
        <location line="-162"/>
        <source>expected a JSON object with crs, origin, field, vehicle, timing, path_style, anchor_order or row_order</source>
        <translation>應為含有 crs、origin、field、vehicle、timing、path_style、anchor_order 或 row_order 的 JSON 物件</translation>
    </message>
    <message>
        <location line="+138"/>
        <source>cannot write the mission file: %1</source>
        <translation>無法寫入任務檔：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>writing the mission file failed: %1</source>
        <translation>寫入任務檔失敗：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>saving the mission file failed: %1</source>
        <translation>儲存任務檔失敗：%1</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>not a StripPilot mission file (expected a JSON object)</source>
        <translation>不是 StripPilot 任務檔（應為 JSON 物件）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>not a StripPilot mission file (&quot;format&quot; is not &quot;%1&quot;)</source>
        <translation>不是 StripPilot 任務檔（「format」不是「%1」）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected the format version number</source>
        <translation>應為格式版本號碼</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>mission format version %1 is not supported by this StripPilot (it reads versions 1 to %2)</source>
        <translation>此版 StripPilot 不支援任務格式版本 %1（可讀取版本 1 到 %2）</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>%1: the stored path differs from the one planned from its anchors and settings; the re-planned path is used.</source>
        <translation>%1：儲存的路徑與依其測量點和設定規劃出的不同；改用重新規劃的路徑。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: the stored rows (which anchors make which row) differ from those paired from the anchors now; the new pairing is used.</source>
        <translation>%1：儲存的各行（哪些測量點組成哪一行）與目前由測量點配對的結果不同；採用新的配對。</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>cannot open the mission file: %1</source>
        <translation>無法開啟任務檔：%1</translation>
    </message>
</context>
<context>
    <name>sp::ParameterDock</name>
    <message>
        <location filename="../widgets/docks/parameter_dock.cpp" line="+28"/>
        <source>Parameters</source>
        <translation>參數</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Vehicle (Table I)</source>
        <translation>車輛（表 I）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Track w</source>
        <translation>輪距 w</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+2"/>
        <location line="+2"/>
        <location line="+2"/>
        <location line="+22"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="-31"/>
        <source>Distance between the left and right wheel centre lines, metres</source>
        <translation>左右車輪中心線之間的距離，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Body length l</source>
        <translation>車身長度 l</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the body, for the headland footprint check, metres</source>
        <translation>車身長度，用於田頭車體範圍檢查，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheelbase L</source>
        <translation>軸距 L</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance between the front and rear axles, metres</source>
        <translation>前後輪軸之間的距離，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tyre width</source>
        <translation>輪胎寬度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width of a tyre; a wheel is on a bed when its edge crosses the bed edge, metres</source>
        <translation>輪胎寬度；輪胎邊緣越過畦邊即算壓畦，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steering limit δmax</source>
        <translation>轉向角上限 δmax</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest steering angle of each axle, degrees</source>
        <translation>每個輪軸的最大轉向角，度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max row speed</source>
        <translation>最大行上速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fastest the robot may drive along a row (its drive, the crop, a mounted implement), metres per second; a faster row fails the checks</source>
        <translation>機器人沿行行駛的最高容許速度（受驅動、作物與掛載機具限制），單位為公尺每秒；行駛更快的行無法通過檢查</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max turn speed</source>
        <translation>最大迴轉速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fastest the robot may drive in a headland turn, metres per second; a faster turn fails the checks</source>
        <translation>機器人在田頭迴轉時的最高容許速度，單位為公尺每秒；更快的迴轉無法通過檢查</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>May reverse (K-turns)</source>
        <translation>可倒車（K 形迴轉）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>On: where no forward turn fits the headland, the planner may use a three-point turn with a reverse leg. Off: forward turns only.</source>
        <translation>開：當沒有前進迴轉能放進田頭時，規劃器可使用含倒車段的三點迴轉。關：只用前進迴轉。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Field (Table II)</source>
        <translation>田區（表 II）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bed width w_f</source>
        <translation>畦寬 w_f</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Width of a crop bed (strip), metres</source>
        <translation>作物畦（帶狀）的寬度，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Furrow width w_p</source>
        <translation>溝寬 w_p</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Width of the furrow between two beds, metres</source>
        <translation>兩畦之間溝的寬度，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Wheel clearance w_w</source>
        <translation>車輪間距 w_w</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Design clearance of a wheel centre line to the bed edge, metres</source>
        <translation>車輪中心線到畦邊的設計間距，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Headland depth w_b</source>
        <translation>田頭深度 w_b</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Depth of the headland beyond the bed ends, metres</source>
        <translation>田頭延伸到畦端外的深度，公尺</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Turn radius r_m</source>
        <translation>迴轉半徑 r_m</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Planning radius of the U-turn; must be at least (w_f + w_p)/2, metres</source>
        <translation>規劃迴轉的半徑；至少須為 (w_f + w_p)/2，公尺</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Path and timing</source>
        <translation>路徑與時間</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Straight rows, smooth turns</source>
        <translation>直行、平順迴轉</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Paper&apos;s spline (Table III)</source>
        <translation>論文的雲形曲線（表 III）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Straight rows: every row exactly on its centre line, turns in the headland as wide as fits (at most r_m). Paper&apos;s spline: one spline through the Table III points, as in the paper; its rows bulge and its turn can be tighter than the robot can steer.</source>
        <translation>直行：每一行都剛好走在中心線上，在田頭內以放得下的最大半徑迴轉（最多 r_m）。論文的雲形曲線：如論文所述，以一條雲形曲線通過表 III 的各點；行會向外凸出，迴轉也可能比機器人能轉的還急。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Path style</source>
        <translation>路徑樣式</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Automatic: least time that fits</source>
        <translation>自動：放得下且時間最短</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serpentine: the next row each time</source>
        <translation>蛇行：每次進入下一行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skip rows</source>
        <translation>跳行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>As surveyed</source>
        <translation>依測量順序</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The order the rows are driven in. Automatic: the order of least total time whose every turn fits the headland. Skip rows: turn into the row K + 1 further and come back later for the rows skipped, so that each turn spans more than one row spacing.</source>
        <translation>各行的行駛順序。自動：每個迴轉都放得進田頭、且總時間最短的順序。跳行：迴轉進入再往後 K + 1 行的那一行，稍後再回來走跳過的行，使每次迴轉跨越不只一個行距。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>K = </source>
        <translation>K = </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rows skipped by each turn</source>
        <translation>每次迴轉跳過的行數</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Row order</source>
        <translation>行駛順序</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>By their places and names</source>
        <translation>依位置與名稱</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>In driving order, pairs as listed</source>
        <translation>依行駛順序，逐對列出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How the anchors pair into rows. By their places and names: in any survey order, each row&apos;s start paired with its end and the rows ordered across the field. In driving order: anchors 1 and 2 are the first row as driven, 3 and 4 the second, and so on.</source>
        <translation>測量點如何配成各行。依位置與名稱：任何測量順序皆可，每一行的起點與終點配對，各行依田區橫向排序。依行駛順序：第 1 與第 2 個測量點是行駛的第一行，第 3 與第 4 個是第二行，依此類推。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Anchor pairing</source>
        <translation>測量點配對</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Same time for every segment</source>
        <translation>每個路段時間相同</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>On: every path segment takes the segment time (the paper: 40 s). Off: times from the speeds.</source>
        <translation>開啟：每個路段都花費路段時間（論文：40 s）。關閉：由速度計算時間。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Segment time T</source>
        <translation>路段時間 T</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time for each path segment, seconds</source>
        <translation>每個路段的時間，秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Row speed</source>
        <translation>行進速度</translation>
    </message>
    <message>
        <location line="-97"/>
        <location line="+3"/>
        <location line="+94"/>
        <location line="+1"/>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Speed along the rows, metres per second</source>
        <translation>沿行行駛的速度，公尺/秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Turn speed</source>
        <translation>迴轉速度</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Speed in the U-turns, metres per second</source>
        <translation>迴轉時的速度，公尺/秒</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Coordinate reference system</source>
        <translation>座標參考系統</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plane CRS of the mission as an EPSG code, e.g. EPSG:3826 (TWD97 / TM2 zone 121) or a UTM zone</source>
        <translation>任務的平面座標參考系統，以 EPSG 代碼表示，例如 EPSG:3826（TWD97 / TM2 121 分帶）或某個 UTM 分帶</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Apply</source>
        <translation>套用</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>EPSG</source>
        <translation>EPSG</translation>
    </message>
    <message>
        <location line="+131"/>
        <source>Rows bulge up to %1 m: the straight-rows style keeps them on their centre lines.</source>
        <translation>各行最多偏離 %1 m：直行樣式讓它們保持在中心線上。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The paper&apos;s spline turns tighter than the robot steers: the straight-rows style keeps its turns within the steering limit.</source>
        <translation>論文的雲形曲線轉得比機器人能轉向的還急：直行樣式讓迴轉保持在轉向極限之內。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use straight rows</source>
        <translation>改用直行</translation>
    </message>
</context>
<context>
    <name>sp::PathCheck</name>
    <message>
        <location filename="../core/plan/path_check.cpp" line="+2094"/>
        <source>Row %1 bulges %2 off its straight centre line at %3 %4; the tolerance is %5.</source>
        <translation>第 %1 行在 %3 %4 偏離其直線中心線 %2；容許值為 %5。</translation>
    </message>
    <message>
        <location line="+83"/>
        <source>The path turns with a radius of %1 at %2 %3, tighter than the vehicle can turn: its physical minimum radius is %4 with a steering limit of %5 degrees.</source>
        <translation>路徑在 %2 %3 以 %1 的半徑轉彎，比車輛能轉的還急：在轉向角上限 %5 度下，車輛的實際最小半徑為 %4。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The path turns with a radius of %1 at %2 %3, tighter than the planning turn radius r_m = %4.</source>
        <translation>路徑在 %2 %3 以 %1 的半徑轉彎，比規劃迴轉半徑 r_m = %4 還急。</translation>
    </message>
    <message>
        <location line="-75"/>
        <source>front-left</source>
        <translation>左前</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>front-right</source>
        <translation>右前</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rear-left</source>
        <translation>左後</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rear-right</source>
        <translation>右後</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>row %1&apos;s bed</source>
        <translation>第 %1 行的畦</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a bed</source>
        <translation>一條畦</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The %1 wheel runs over beds for %2 in all; the longest stretch, %3, starts on %4 at %5 %6.</source>
        <translation>%1車輪壓上畦的長度共 %2；最長的一段為 %3，於 %5 %6 從%4開始。</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>front left</source>
        <translation>左前</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>front right</source>
        <translation>右前</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rear left</source>
        <translation>左後</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rear right</source>
        <translation>右後</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>During the turn after row %1 the robot&apos;s %2 corner leaves the field by %3 at %4 %5.</source>
        <translation>在第 %1 行之後的迴轉中，機器人的%2角於 %4 %5 超出田區 %3。</translation>
    </message>
    <message>
        <location line="+114"/>
        <source>Row %1 is driven at up to %2 m/s (t = %3 s), faster than the %4 m/s the robot may drive along a row. Lower the row speed, or the maximum row speed if the robot and the crop allow it.</source>
        <translation>第 %1 行的行駛速度最高達 %2 m/s（t = %3 s），超過機器人沿行容許的 %4 m/s。請降低行上速度；若機器人與作物允許，也可提高最大行上速度。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The turn after row %1 is driven at up to %2 m/s (t = %3 s), faster than the %4 m/s the robot may drive in a turn. Lower the turn speed, or the maximum turn speed.</source>
        <translation>第 %1 行之後的迴轉速度最高達 %2 m/s（t = %3 s），超過機器人迴轉時容許的 %4 m/s。請降低迴轉速度，或調整最大迴轉速度。</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>The turn from row %1 to row %2 is driven at %3 m/s on average, less than a tenth of row %1&apos;s %4 m/s: the robot crawls through the headland. Plan by row and turn speeds rather than one time for every segment.</source>
        <translation>從第 %1 行到第 %2 行的迴轉平均速度為 %3 m/s，不到第 %1 行 %4 m/s 的十分之一：機器人在田頭幾乎是爬行。請改以行上與迴轉速度規劃，而非每段使用相同時間。</translation>
    </message>
</context>
<context>
    <name>sp::PlanWait</name>
    <message>
        <location filename="../app/desktop/files/plan_wait.cpp" line="+15"/>
        <source>Planning the current edits before %1…</source>
        <translation>在%1之前，先規劃目前的編輯…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>sp::Planner</name>
    <message>
        <location filename="../core/plan/cubic_spline.cpp" line="+38"/>
        <source>A spline needs at least 2 knots, but %1 were given.</source>
        <translation>雲形曲線至少需要 2 個節點，但只給了 %1 個。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A spline through %1 knots needs %2 segment times, but %3 were given.</source>
        <translation>通過 %1 個節點的雲形曲線需要 %2 個段落時間，但給了 %3 個。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Knot %1 is not a finite position (x = %2 m, y = %3 m).</source>
        <translation>節點 %1 不是有限的位置（x = %2 m，y = %3 m）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+20"/>
        <source>knot %1</source>
        <translation>節點 %1</translation>
    </message>
    <message>
        <location line="-15"/>
        <location line="+106"/>
        <source>Segment %1 has time T = %2 s; a segment time must be finite and positive.</source>
        <translation>第 %1 段的時間 T = %2 s；段落時間必須是有限的正數。</translation>
    </message>
    <message>
        <location line="-102"/>
        <location line="+106"/>
        <location line="+6"/>
        <location filename="../core/plan/segment_times.cpp" line="+59"/>
        <location line="+10"/>
        <source>segment %1</source>
        <translation>第 %1 段</translation>
    </message>
    <message>
        <location line="-108"/>
        <source>The start velocity (%1 m/s, %2 m/s) is not finite.</source>
        <translation>起始速度（%1 m/s，%2 m/s）不是有限數值。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>knot 0</source>
        <translation>節點 0</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The end velocity (%1 m/s, %2 m/s) is not finite.</source>
        <translation>結束速度（%1 m/s，%2 m/s）不是有限數值。</translation>
    </message>
    <message>
        <location line="+85"/>
        <source>A spline needs at least one segment, but none were given.</source>
        <translation>雲形曲線至少需要一段，但一段也沒有給。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Segment %1 has a coefficient that is not a finite number.</source>
        <translation>第 %1 段有非有限數值的係數。</translation>
    </message>
    <message>
        <location filename="../core/plan/path_planner.cpp" line="+26"/>
        <source>%1 knots make %2 segments, but %3 %4 were given.</source>
        <translation>%1 個節點構成 %2 段，但給了 %3 個%4。</translation>
    </message>
    <message>
        <location line="+20"/>
        <location line="+17"/>
        <source>row %1</source>
        <translation>第 %1 行</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>row %1 (anchors %2 -&gt; %3)</source>
        <translation>第 %1 行（測量點 %2 -&gt; %3）</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The end points of %1 are not finite positions.</source>
        <translation>%1的端點不是有限的位置。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 has zero length: its start and end coincide, so it has no direction.</source>
        <translation>%1長度為零：起點與終點重合，因此沒有方向。</translation>
    </message>
    <message>
        <location line="+144"/>
        <source>A path needs at least 2 knots, but %1 were given.</source>
        <translation>路徑至少需要 2 個節點，但只給了 %1 個。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>segment roles</source>
        <translation>段落角色</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>segment rows</source>
        <translation>段落所屬行</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>segment times</source>
        <translation>段落時間</translation>
    </message>
    <message>
        <location line="+23"/>
        <location filename="../core/plan/route_planner.cpp" line="+461"/>
        <location filename="../core/plan/straight_rows.cpp" line="+110"/>
        <source>There are no rows to plan a path through.</source>
        <translation>沒有可規劃路徑的行。</translation>
    </message>
    <message>
        <location line="+6"/>
        <location filename="../core/plan/straight_rows.cpp" line="+8"/>
        <source>The segment time is %1 s; it must be finite and positive.</source>
        <translation>段落時間為 %1 s；必須是有限的正數。</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Cannot plan the U-turn from %1 to %2: %3</source>
        <translation>無法規劃從%1到%2的迴轉：%3</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../core/plan/route_planner.cpp" line="-205"/>
        <location filename="../core/plan/straight_rows.cpp" line="-27"/>
        <source>row %1 -&gt; row %2</source>
        <translation>第 %1 行 -&gt; 第 %2 行</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The start of %1 lies %2 %3 the U-turn circle (radius r_m = %4) from %5: the surveyed row spacing is %6 and the start is %7 %8 the end of the row, but the turn is planned for w_f + w_p = %9, so the turn does not end on the circle.</source>
        <translation>%1的起點位於從%5出發的迴轉圓（半徑 r_m = %4）%3 %2 處：測量到的行距為 %6，起點%8該行終點 %7，但迴轉是以 w_f + w_p = %9 規劃的，因此迴轉不會結束在圓上。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>outside</source>
        <translation>外</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inside</source>
        <translation>內</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>beyond</source>
        <translation>超過</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>short of</source>
        <translation>未達</translation>
    </message>
    <message>
        <location filename="../core/plan/segment_times.cpp" line="-41"/>
        <source>The row speed is %1 m/s; it must be finite and positive.</source>
        <translation>行內速度為 %1 m/s；必須是有限的正數。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The turn speed is %1 m/s; it must be finite and positive.</source>
        <translation>迴轉速度為 %1 m/s；必須是有限的正數。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Segment times need at least 2 knots, but %1 were given.</source>
        <translation>段落時間至少需要 2 個節點，但只給了 %1 個。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 knots make %2 segments, but %3 segment roles were given.</source>
        <translation>%1 個節點構成 %2 段，但給了 %3 個段落角色。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Segment %1 (knot %1 to knot %2) has a knot that is not a finite position.</source>
        <translation>第 %1 段（節點 %1 到節點 %2）有不是有限位置的節點。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Segment %1 has zero length: knots %1 and %2 coincide at (%3 m, %4 m), so no segment time follows from a speed.</source>
        <translation>第 %1 段長度為零：節點 %1 與 %2 重合於（%3 m，%4 m），因此無法由速度算出段落時間。</translation>
    </message>
    <message numerus="yes">
        <location filename="../core/plan/straight_rows.cpp" line="+4"/>
        <source> and %n more</source>
        <translation>
            <numerusform>，另有 %n 個</numerusform>
        </translation>
    </message>
    <message>
        <location line="+31"/>
        <source>The %1 speed is %2 m/s; it must be finite and positive.</source>
        <translation>%1速度為 %2 m/s；必須是有限的正數。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The straight-rows %1 is %2; it must be finite and positive.</source>
        <translation>直行樣式的 %1 為 %2；必須是有限的正數。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The straight-rows headland margin (%1 m) and bed margin (%2 m) must be finite and not negative.</source>
        <translation>直行樣式的田頭餘裕（%1 m）與畦邊餘裕（%2 m）必須是有限且非負的數值。</translation>
    </message>
    <message>
        <location line="+303"/>
        <source>%1 to %2</source>
        <translation>%1 到 %2</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n turn(s) bend with a radius of %1, less than r_m = %2: a turn of radius r_m would not fit the headland of w_b = %3, and this is the largest that fits (%4).</source>
        <translation>
            <numerusform>%n 個迴轉的轉彎半徑為 %1，小於 r_m = %2：半徑 r_m 的迴轉放不進 w_b = %3 的田頭，這是放得下的最大半徑（%4）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>%n turn(s) are K-turns with reverse legs, since no forward turn fits the headland of w_b = %1 (%2).</source>
        <translation>
            <numerusform>%n 個迴轉為含倒車段的 K 形迴轉，因為沒有前進迴轉放得進 w_b = %1 的田頭（%2）。</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../core/plan/route_planner.cpp" line="-180"/>
        <source>the turn from %1 to %2</source>
        <translation>從%1到%2的迴轉</translation>
    </message>
    <message>
        <location line="+169"/>
        <source>Cannot plan %1: %2</source>
        <translation>無法規劃%1：%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot fit %1 into the headland of w_b = %2 with bends of radius %3 or more (%4 x the vehicle&apos;s physical minimum %5): %6. A deeper headland (w_b), a smaller steering-limited radius or another row order is needed.</source>
        <translation>無法把%1放進 w_b = %2 的田頭，且彎道半徑至少 %3（車輛物理最小半徑 %5 的 %4 倍）：%6。需要更深的田頭（w_b）、更小的轉向限制半徑，或另一種行駛順序。</translation>
    </message>
    <message>
        <location line="+268"/>
        <source>for %1, %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>every turn to a neighbouring row fits, but no route through all the rows does</source>
        <translation>每個到相鄰行的迴轉都放得下，但沒有任何路線能走完所有的行</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No row order fits every turn into the headland of w_b = %1 (routes whose turns span up to %2 rows were tried): %3. A deeper headland (w_b) or a smaller steering-limited radius is needed.</source>
        <translation>沒有任何行駛順序能把每個迴轉都放進 w_b = %1 的田頭（已嘗試迴轉跨越至多 %2 行的路線）：%3。需要更深的田頭（w_b）或更小的轉向限制半徑。</translation>
    </message>
    <message>
        <location filename="../core/plan/straight_rows.cpp" line="-80"/>
        <source>%1 of the straight-rows path leaves its centre line by up to %2, more than %3: the spline fit lost its straightness.</source>
        <translation>直行樣式路徑的%1偏離其中心線最多 %2，超過 %3：雲形曲線擬合失去了直線性。</translation>
    </message>
    <message>
        <location filename="../core/plan/turn_geometry.cpp" line="+247"/>
        <source>A headland turn needs a finite positive radius (%1 m) and clothoid length (%2 m) and a finite non-negative straight run (%3 m).</source>
        <translation>田頭迴轉需要有限的正半徑（%1 m）與緩和曲線長度（%2 m），以及有限且非負的直線段（%3 m）。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The next row starts on the line of the row being left (%1 m off it), so there is no side to turn to.</source>
        <translation>下一行的起點位於正要離開的這一行的延長線上（偏離 %1 m），因此沒有可以轉向的一側。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The next row runs %1 degrees off the direction back along the row being left; a headland turn needs it within 45 degrees of antiparallel.</source>
        <translation>下一行的方向與沿原行折返的方向相差 %1 度；田頭迴轉需要兩者在反平行方向 45 度以內。</translation>
    </message>
    <message>
        <location line="+154"/>
        <source>Neither a U nor an omega turn of radius %1 m with %2 m clothoids and at least %3 m straight at each end joins the row end to the next row&apos;s start.</source>
        <translation>以半徑 %1 m、%2 m 緩和曲線、兩端至少 %3 m 直線段的 U 形或 Ω 形迴轉，都無法把行末端接到下一行的起點。</translation>
    </message>
    <message>
        <location filename="../core/plan/uturn.cpp" line="+27"/>
        <source>The end of the row (p3) is not a finite position.</source>
        <translation>行的末端（p3）不是有限的位置。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The start of the next row (p7) is not a finite position.</source>
        <translation>下一行的起點（p7）不是有限的位置。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The row heading is not a finite angle.</source>
        <translation>行的方向不是有限的角度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The row spacing w_f + w_p is %1; it must be finite and positive.</source>
        <translation>行距 w_f + w_p 為 %1；必須是有限的正數。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The turn radius r_m is %1; it must be finite and positive.</source>
        <translation>迴轉半徑 r_m 為 %1；必須是有限的正數。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The start of the next row (p7) coincides with the end of this row (p3), so there is no U-turn to plan.</source>
        <translation>下一行的起點（p7）與此行的終點（p3）重合，因此沒有需要規劃的迴轉。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The start of the next row (p7) lies on the line of the row being left, %1 %2 p3, so the side of the U-turn is undefined.</source>
        <translation>下一行的起點（p7）位於正要離開的這一行的延長線上，在 p3 %2 %1 處，因此迴轉的方向無法確定。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>ahead of</source>
        <translation>前方</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>behind</source>
        <translation>後方</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Table III has no solution: half the row spacing, (w_f + w_p)/2 = %1, exceeds the turn radius r_m = %2, so the U-turn circle cannot reach the next row; this row spacing needs another turn shape (for example two arcs joined by a straight piece).</source>
        <translation>表 III 無解：行距的一半 (w_f + w_p)/2 = %1 超過迴轉半徑 r_m = %2，因此迴轉圓到不了下一行；這個行距需要其他迴轉形狀（例如以直線段連接的兩段圓弧）。</translation>
    </message>
    <message>
        <location filename="../core/plan/turn_planner.cpp" line="+431"/>
        <source>a U-turn</source>
        <translation>U 形迴轉</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>an omega turn</source>
        <translation>Ω 形迴轉</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>a three-point turn</source>
        <translation>三點迴轉</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a five-point turn</source>
        <translation>五點迴轉</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 needs a headland of %2</source>
        <translation>%1需要 %2 的田頭</translation>
    </message>
    <message>
        <location line="+297"/>
        <source>puts a wheel on the bed of row %1</source>
        <translation>會讓車輪壓到第 %1 行的畦</translation>
    </message>
    <message>
        <location line="+117"/>
        <source>cannot keep its wheels off the beds</source>
        <translation>無法讓車輪避開畦</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>is not allowed: the vehicle may not reverse</source>
        <translation>不允許：車輛不可倒車</translation>
    </message>
</context>
<context>
    <name>sp::Recovery</name>
    <message>
        <location filename="../app/desktop/files/recovery_prompt.cpp" line="+16"/>
        <source>Recover unsaved changes?</source>
        <translation>要回復未儲存的變更嗎？</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>StripPilot did not close properly. It had autosaved unsaved changes at %1.</source>
        <translation>StripPilot 上次沒有正常關閉。它在 %1 自動儲存了尚未儲存的變更。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The mission had not been saved to a file yet.</source>
        <translation>這個任務當時還沒有存成檔案。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The mission belongs to %1.</source>
        <translation>這個任務屬於 %1。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recover</source>
        <translation>回復</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Discard</source>
        <translation>捨棄</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Later</source>
        <translation>稍後</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Recovery failed</source>
        <translation>回復失敗</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The recovery file could not be opened and was kept:
%1</source>
        <translation>無法開啟回復檔，已保留該檔案：
%1</translation>
    </message>
</context>
<context>
    <name>sp::Restart</name>
    <message>
        <location filename="../app/desktop/files/restart_session.cpp" line="+19"/>
        <source>The current edits are still being planned; restart once the plan is in.</source>
        <translation>目前的編輯仍在規劃中；請等規劃完成後再重新啟動。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The current edits cannot be planned (%1), so they cannot be carried over to the restarted StripPilot. Fix or undo them, or save elsewhere first.</source>
        <translation>目前的編輯無法規劃（%1），因此無法帶到重新啟動後的 StripPilot。請先修正或復原這些編輯，或另存到別處。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot create the folder %1 for the restart.</source>
        <translation>無法建立重新啟動用的資料夾 %1。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot write the mission for the restart: %1</source>
        <translation>無法寫入重新啟動用的任務：%1</translation>
    </message>
</context>
<context>
    <name>sp::RobotConnection</name>
    <message>
        <location filename="../app/desktop/robot/robot_connection.cpp" line="+52"/>
        <source>Choose a serial port, or type the path of one (e.g. /dev/ttyUSB0).</source>
        <translation>請選擇序列埠，或輸入其路徑（例如 /dev/ttyUSB0）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The baud rate must be a positive number of bits per second, not %1.</source>
        <translation>鮑率必須是以每秒位元數表示的正數，而不是 %1。</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>No answer to MAV_CMD_MISSION_START: the connection was closed.</source>
        <translation>MAV_CMD_MISSION_START 沒有回應：連線已關閉。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Not connected to a robot: use Robot &gt; Connect first.</source>
        <translation>尚未連線到機器人：請先使用「機器人 &gt; 連線」。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The connection to the robot was lost: %1 Connect again.</source>
        <translation>與機器人的連線中斷：%1 請重新連線。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No robot has answered on %1 yet: waiting for its heartbeat.</source>
        <translation>%1 上尚無機器人回應：正在等待其心跳訊號。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>An upload to the robot is running.</source>
        <translation>正在上傳到機器人。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The mission has no items to upload.</source>
        <translation>任務沒有可上傳的項目。</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>MAV_CMD_MISSION_START was sent and its answer is awaited.</source>
        <translation>已送出 MAV_CMD_MISSION_START，正在等待回應。</translation>
    </message>
    <message numerus="yes">
        <location line="+45"/>
        <source>The robot did not answer MAV_CMD_MISSION_START: no COMMAND_ACK to %n tries, %1 ms apart.</source>
        <translation>
            <numerusform>機器人沒有回應 MAV_CMD_MISSION_START：嘗試 %n 次，每次間隔 %1 ms，都沒有收到 COMMAND_ACK。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+54"/>
        <source>The robot accepted MAV_CMD_MISSION_START (%1) and is driving the mission.</source>
        <translation>機器人已接受 MAV_CMD_MISSION_START（%1），正在執行任務。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The robot refused MAV_CMD_MISSION_START with %1.</source>
        <translation>機器人以 %1 拒絕了 MAV_CMD_MISSION_START。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No answer to MAV_CMD_MISSION_START: %1</source>
        <translation>MAV_CMD_MISSION_START 沒有回應：%1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>ground rover</source>
        <translation>地面車輛</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ground station</source>
        <translation>地面站</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>generic vehicle</source>
        <translation>一般載具</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MAV_TYPE %1</source>
        <translation>MAV_TYPE %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+1"/>
        <source>booting</source>
        <translation>開機中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>calibrating</source>
        <translation>校正中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>standby</source>
        <translation>待命</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>active</source>
        <translation>運作中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>critical</source>
        <translation>嚴重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>emergency</source>
        <translation>緊急</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>powering off</source>
        <translation>關機中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>terminated</source>
        <translation>已終止</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MAV_STATE %1</source>
        <translation>MAV_STATE %1</translation>
    </message>
</context>
<context>
    <name>sp::RobotLink</name>
    <message>
        <location filename="../core/link/mavlink_ftp.cpp" line="+75"/>
        <source>opcode %1</source>
        <translation>操作碼 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>None (no error)</source>
        <translation>None（沒有錯誤）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fail (unknown failure)</source>
        <translation>Fail（不明的失敗）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FailErrno (a file-system error on the robot)</source>
        <translation>FailErrno（機器人上的檔案系統錯誤）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>InvalidDataSize (payload size is invalid)</source>
        <translation>InvalidDataSize（資料大小不正確）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>InvalidSession (session is not currently open)</source>
        <translation>InvalidSession（工作階段目前未開啟）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>NoSessionsAvailable (all available sessions are already in use)</source>
        <translation>NoSessionsAvailable（所有可用的工作階段都在使用中）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>EOF (offset past end of file)</source>
        <translation>EOF（位移超過檔案結尾）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>UnknownCommand (unknown command / opcode)</source>
        <translation>UnknownCommand（不明的指令或操作碼）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FileExists (file/directory already exists)</source>
        <translation>FileExists（檔案或資料夾已存在）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FileProtected (file/directory is write protected)</source>
        <translation>FileProtected（檔案或資料夾有防寫保護）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FileNotFound (file/directory not found)</source>
        <translation>FileNotFound（找不到檔案或資料夾）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>error %1</source>
        <translation>錯誤 %1</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>The path on the robot must be 1 to %1 bytes long, not %2.</source>
        <translation>機器人上的路徑長度必須是 1 到 %1 位元組，而不是 %2。</translation>
    </message>
    <message>
        <location line="+23"/>
        <location filename="../core/link/mission_transfer.cpp" line="+197"/>
        <location filename="../core/serial/upload_session.cpp" line="+62"/>
        <source>The upload was cancelled.</source>
        <translation>上傳已取消。</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>%1 (%2 bytes) is on the robot with CRC32 0x%3, checked; closing the session was refused.</source>
        <translation>%1（%2 位元組）已在機器人上，CRC32 為 0x%3，已核對；但關閉工作階段遭到拒絕。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The robot refused %1 for %2 at byte %3: %4.</source>
        <translation>機器人拒絕了 %2 的 %1（位元組 %3）：%4。</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>The robot&apos;s copy of %1 has CRC32 0x%2, the file sent has 0x%3.</source>
        <translation>機器人上的 %1 副本 CRC32 為 0x%2，送出的檔案為 0x%3。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1 (%2 bytes) is on the robot with CRC32 0x%3, checked.</source>
        <translation>%1（%2 位元組）已在機器人上，CRC32 為 0x%3，已核對。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1 (%2 bytes) is on the robot with CRC32 0x%3, checked; the robot did not confirm closing the session.</source>
        <translation>%1（%2 位元組）已在機器人上，CRC32 為 0x%3，已核對；機器人沒有確認關閉工作階段。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The robot did not answer %1 for %2 at byte %3: %4 tries, %5 ms apart.</source>
        <translation>機器人沒有回應 %2 的 %1（位元組 %3）：嘗試 %4 次，每次間隔 %5 ms。</translation>
    </message>
    <message>
        <location filename="../core/link/mavlink_messages.cpp" line="+450"/>
        <source>MAV_MISSION_RESULT %1</source>
        <translation>MAV_MISSION_RESULT %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>An unknown mission result (%1).</source>
        <translation>不明的任務結果（%1）。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>MAV_RESULT %1</source>
        <translation>MAV_RESULT %1</translation>
    </message>
    <message>
        <location filename="../core/link/mission_items.cpp" line="+254"/>
        <source>The chord tolerance must be a positive number of metres, not %1.</source>
        <translation>弦距容許值必須是以公尺為單位的正數，而不是 %1。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The item limit must allow at least 3 items (home and two waypoints), not %1.</source>
        <translation>項目上限至少要能容納 3 個項目（起始點與兩個航點），而不是 %1。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The speed step (%1 m/s) must not be negative and the minimum speed (%2 m/s) must be positive.</source>
        <translation>速度級距（%1 m/s）不可為負，最低速度（%2 m/s）必須為正。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The mission has no path to send to the robot.</source>
        <translation>任務沒有可送到機器人的路徑。</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>The mission needs %1 items at a chord tolerance of %2 m, more than the robot&apos;s limit of %3 items; a tolerance of %4 m would fit (%5 items).</source>
        <translation>以 %2 m 的弦距容許值，任務需要 %1 個項目，超過機器人的上限 %3 個；容許值 %4 m 即可容納（%5 個項目）。</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>The mission has no resolved CRS or local origin.</source>
        <translation>任務沒有確定的座標參考系統或本地原點。</translation>
    </message>
    <message>
        <location filename="../core/link/mission_transfer.cpp" line="-175"/>
        <source>%1 %2 was sent, %3 came back</source>
        <translation>%1 送出的是 %2，讀回的是 %3</translation>
    </message>
    <message>
        <location line="+157"/>
        <source>There are no mission items to upload.</source>
        <translation>沒有可上傳的任務項目。</translation>
    </message>
    <message>
        <location line="+87"/>
        <source>%1, though it still holds the upload open: it refused a mission list request with %2.</source>
        <translation>%1，但它仍保持上傳開啟：它以 %2 拒絕了任務清單請求。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The robot rejected the mission with %1: %2</source>
        <translation>機器人以 %1 拒絕了任務：%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The robot acknowledged the mission after %1 of %2 items were requested; it cannot hold all of them.</source>
        <translation>機器人在 %2 個項目中只請求了 %1 個後就確認了任務；它無法容納全部項目。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The robot refused the read-back with %1: %2</source>
        <translation>機器人以 %1 拒絕了讀回：%2</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>its mission was empty on read-back (MISSION_COUNT 0) after it had accepted the %1 items</source>
        <translation>在它接受 %1 個項目後，讀回時任務是空的（MISSION_COUNT 0）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The robot holds %1 items after the upload, but %2 were sent.</source>
        <translation>上傳後機器人持有 %1 個項目，但送出的是 %2 個。</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>its mission was empty on read-back (MISSION_COUNT 0 after item %1 of %2 had been read back)</source>
        <translation>讀回時它的任務是空的（在讀回 %2 個項目中的第 %1 個後 MISSION_COUNT 為 0）</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>it stopped requesting items after item %1 of %2, then answered a mission list request with a count of %3, so it was no longer receiving the upload</source>
        <translation>它在 %2 個項目中的第 %1 個之後停止請求項目，之後以數量 %3 回應任務清單請求，因此它已不再接收這次上傳</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The robot appears to have rebooted: %1; restarting the upload is off (maxRestarts 0).</source>
        <translation>機器人似乎重新開機了：%1；重新上傳的功能已關閉（maxRestarts 0）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The robot appears to have rebooted again: %1; the upload was already restarted %2, the most allowed (maxRestarts %3).</source>
        <translation>機器人似乎又重新開機了：%1；上傳已重新開始過%2，已達上限（maxRestarts %3）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+61"/>
        <source>once</source>
        <translation>一次</translation>
    </message>
    <message>
        <location line="-60"/>
        <location line="+61"/>
        <source>%1 times</source>
        <translation>%1 次</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>Item %1 of %2 read back differs from the one sent: %3.</source>
        <translation>讀回的第 %1 個項目（共 %2 個）與送出的不同：%3。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>The robot holds the %1 items sent: read back and identical, item by item.</source>
        <translation>機器人持有送出的 %1 個項目：已讀回並逐項核對相同。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The robot holds the %1 items sent: read back and identical, item by item, after restarting the upload %2 (the robot appears to have rebooted: %3).</source>
        <translation>機器人持有送出的 %1 個項目：已讀回並逐項核對相同，期間重新上傳了%2（機器人似乎重新開機了：%3）。</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>The transfer took longer than its budget of %1 s.</source>
        <translation>傳輸時間超過其預算 %1 s。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>The robot did not answer the mission count: no MISSION_REQUEST_INT after %1 tries, %2 ms apart.</source>
        <translation>機器人沒有回應任務數量：嘗試 %1 次，每次間隔 %2 ms，都沒有收到 MISSION_REQUEST_INT。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The robot stopped requesting items after item %1 of %2: no answer to %3 tries, %4 ms apart.</source>
        <translation>機器人在 %2 個項目中的第 %1 個之後停止請求項目：嘗試 %3 次，每次間隔 %4 ms，都沒有回應。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The robot did not acknowledge the mission after its last item: %1 tries, %2 ms apart.</source>
        <translation>機器人在最後一個項目之後沒有確認任務：嘗試 %1 次，每次間隔 %2 ms。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The robot did not answer the read-back request (MISSION_REQUEST_LIST): %1 tries, %2 ms apart.</source>
        <translation>機器人沒有回應讀回請求（MISSION_REQUEST_LIST）：嘗試 %1 次，每次間隔 %2 ms。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The robot did not send item %1 of %2 on read-back: %3 requests, %4 ms apart.</source>
        <translation>讀回時機器人沒有送出第 %1 個項目（共 %2 個）：請求 %3 次，每次間隔 %4 ms。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1, and it did not answer %2 mission list requests (MISSION_REQUEST_LIST) either, %3 ms apart.</source>
        <translation>%1，而且它也沒有回應 %2 次任務清單請求（MISSION_REQUEST_LIST），每次間隔 %3 ms。</translation>
    </message>
    <message>
        <location filename="../core/serial/mavlink_link.cpp" line="+57"/>
        <source>Could not open the serial port %1: %2.</source>
        <translation>無法開啟序列埠 %1：%2。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not set %1 baud, 8N1 on the serial port %2: %3.</source>
        <translation>無法將序列埠 %2 設為 %1 鮑、8N1：%3。</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Could not set %1 baud on the serial port %2: %3.</source>
        <translation>無法將序列埠 %2 設為 %1 鮑：%3。</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+49"/>
        <source>writing to it failed (%1)</source>
        <translation>寫入失敗（%1）</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>it disappeared (%1)</source>
        <translation>它消失了（%1）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>reading from it failed (%1)</source>
        <translation>讀取失敗（%1）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>it reported an error (%1)</source>
        <translation>它回報錯誤（%1）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>its device node is gone</source>
        <translation>它的裝置節點不見了</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The serial port %1 was lost: %2.</source>
        <translation>序列埠 %1 中斷：%2。</translation>
    </message>
    <message>
        <location filename="../core/serial/upload_session.cpp" line="-18"/>
        <source>The serial port is not open.</source>
        <translation>序列埠未開啟。</translation>
    </message>
    <message>
        <location line="+101"/>
        <source>%1 The mission file (%2 bytes) was written to %3 by MAVLink FTP and its CRC32 matches.</source>
        <translation>%1 任務檔（%2 位元組）已透過 MAVLink FTP 寫入 %3，CRC32 相符。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The mission was verified, but sending the mission file failed: %1</source>
        <translation>任務已驗證，但傳送任務檔失敗：%1</translation>
    </message>
</context>
<context>
    <name>sp::RobotMenu</name>
    <message>
        <location filename="../app/desktop/robot/robot_menu.cpp" line="+33"/>
        <source>no mission</source>
        <translation>沒有任務</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not started</source>
        <translation>尚未開始</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>active</source>
        <translation>執行中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>paused</source>
        <translation>已暫停</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>complete</source>
        <translation>已完成</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>emergency</source>
        <translation>緊急</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>alert</source>
        <translation>警報</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>critical</source>
        <translation>嚴重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>error</source>
        <translation>錯誤</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>notice</source>
        <translation>注意</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>info</source>
        <translation>資訊</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>debug</source>
        <translation>除錯</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Robot</source>
        <translation>機器人(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Connect...</source>
        <translation>連線(&amp;C)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open the robot&apos;s serial port (MAVLink 2) and wait for its heartbeat</source>
        <translation>開啟機器人的序列埠（MAVLink 2）並等待其心跳訊號</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Disconnect</source>
        <translation>中斷連線(&amp;D)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Disconnected from the robot.</source>
        <translation>已與機器人中斷連線。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Close the serial port; an upload still running is cancelled</source>
        <translation>關閉序列埠；仍在進行的上傳會被取消</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Upload Mission...</source>
        <translation>上傳任務(&amp;U)...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Send the planned path to the robot as mission items, read them back and compare them</source>
        <translation>將規劃路徑以任務項目送到機器人，再讀回比對</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Start Mission</source>
        <translation>開始任務(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tell the robot to drive its mission (MAV_CMD_MISSION_START)</source>
        <translation>要求機器人執行其任務（MAV_CMD_MISSION_START）</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Robot connection lost: %1</source>
        <translation>與機器人的連線中斷：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The robot&apos;s heartbeat stopped: nothing heard for more than %1 s.</source>
        <translation>機器人的心跳訊號停止了：超過 %1 s 沒有收到任何訊息。</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 %2: %3</source>
        <translation>%1 %2：%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robot (%1): %2</source>
        <translation>機器人（%1）：%2</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>Upload verified: %n item(s).</source>
        <translation>
            <numerusform>上傳已驗證：%n 個項目。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Upload failed: %1</source>
        <translation>上傳失敗：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Opened %1 at %2 baud; waiting for the robot&apos;s heartbeat.</source>
        <translation>已以 %2 鮑開啟 %1；正在等待機器人的心跳訊號。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Connect to robot</source>
        <translation>連線到機器人</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>uploading</source>
        <translation>上傳</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Sent MAV_CMD_MISSION_START to the robot; waiting for its COMMAND_ACK.</source>
        <translation>已送出 MAV_CMD_MISSION_START 給機器人；正在等待其 COMMAND_ACK。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The robot&apos;s position cannot be drawn on the map: %1</source>
        <translation>無法在地圖上繪出機器人的位置：%1</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Upload the planned path to the robot (Ctrl+U)</source>
        <translation>將規劃路徑上傳到機器人（Ctrl+U）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start the robot&apos;s mission</source>
        <translation>開始機器人的任務</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Robot: not connected</source>
        <translation>機器人：未連線</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No robot link: Robot &gt; Connect opens one (MAVLink 2 over a serial port).</source>
        <translation>沒有機器人連線：「機器人 &gt; 連線」可開啟連線（透過序列埠的 MAVLink 2）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Robot: waiting for heartbeat on %1…</source>
        <translation>機器人：正在 %1 上等待心跳訊號…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 is open at %2 baud; no robot has sent a HEARTBEAT yet.</source>
        <translation>%1 已以 %2 鮑開啟；尚無機器人送出 HEARTBEAT。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;b style=&apos;color:#c00000&apos;&gt;Robot %1: heartbeat lost (none for over %2 s)&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c00000&apos;&gt;機器人 %1：心跳訊號中斷（超過 %2 s 沒有收到）&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Robot %1: %2, %3</source>
        <translation>機器人 %1：%2，%3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> · item %1/%2</source>
        <translation> · 項目 %1/%2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> · item %1</source>
        <translation> · 項目 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, %1</source>
        <translation>，%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> · reached %1</source>
        <translation> · 已到達 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>System %1, component %2 (%3) on %4 at %5 baud; we are system %6.</source>
        <translation>系統 %1、元件 %2（%3），於 %4，%5 鮑；我方為系統 %6。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The robot heads for mission item %1 (MISSION_CURRENT); the last it reached is %2.</source>
        <translation>機器人正前往任務項目 %1（MISSION_CURRENT）；最後到達的是 %2。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none</source>
        <translation>無</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b style=&apos;color:#c00000&apos;&gt;Robot: port lost&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:#c00000&apos;&gt;機器人：連接埠中斷&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Messages from the robot:</source>
        <translation>來自機器人的訊息：</translation>
    </message>
</context>
<context>
    <name>sp::SimPlotWidget</name>
    <message>
        <location filename="../widgets/simview/sim_plot_widget.cpp" line="+80"/>
        <source>target ψ_ref</source>
        <translation>目標 ψ_ref</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>actual ψ</source>
        <translation>實際 ψ</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>w_dl (m)</source>
        <translation>w_dl (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>w_dr (m)</source>
        <translation>w_dr (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left track w_dl</source>
        <translation>左輪跡 w_dl</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>right track w_dr</source>
        <translation>右輪跡 w_dr</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>cross-track error</source>
        <translation>橫向誤差</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>front δ_f</source>
        <translation>前輪 δ_f</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>rear δ_r</source>
        <translation>後輪 δ_r</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Sliding variable S (eq. 25)</source>
        <translation>滑動變數 S（式 25）</translation>
    </message>
    <message>
        <location line="+388"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location line="-33"/>
        <source>Export</source>
        <translation>匯出</translation>
    </message>
    <message>
        <location line="-385"/>
        <source>Heading (deg)</source>
        <translation>航向 (deg)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ψ (deg)</source>
        <translation>ψ (deg)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Lane margins (m)</source>
        <translation>畦邊餘裕 (m)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cross-track error (cm, + left)</source>
        <translation>橫向誤差（cm，左為 +）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>e (cm)</source>
        <translation>e (cm)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Steering angles (deg)</source>
        <translation>轉向角 (deg)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>δ (deg)</source>
        <translation>δ (deg)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S_x (m/s)</source>
        <translation>S_x (m/s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>S_y (m/s)</source>
        <translation>S_y (m/s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>S_ψ (rad/s)</source>
        <translation>S_ψ (rad/s)</translation>
    </message>
    <message>
        <location line="+350"/>
        <source>Save this plot as PNG or PDF, or its data as CSV (also on the right-click menu)</source>
        <translation>將此圖存成 PNG 或 PDF，或將資料存成 CSV（右鍵選單也有）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save as PNG...</source>
        <translation>存成 PNG...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as PDF...</source>
        <translation>存成 PDF...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save data as CSV...</source>
        <translation>資料存成 CSV...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reset zoom</source>
        <translation>重設縮放</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Time t in s. Wheel: zoom; drag: pan; click: go to that time; double-click: whole run</source>
        <translation>時間 t，單位 s。滾輪：縮放；拖曳：平移；點選：跳到該時間；按兩下：顯示整段模擬</translation>
    </message>
    <message>
        <location line="+80"/>
        <source>&lt;span style=&apos;color:%1&apos;&gt;- -&lt;/span&gt; bed edge ±%2</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;- -&lt;/span&gt; 畦邊 ±%2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;span style=&apos;color:#808080&apos;&gt;···&lt;/span&gt; ±w/2 = %1</source>
        <translation>&lt;span style=&apos;color:#808080&apos;&gt;···&lt;/span&gt; ±w/2 = %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&lt;span style=&apos;color:%1&apos;&gt;- -&lt;/span&gt; limit ±%2°</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;- -&lt;/span&gt; 上限 ±%2°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&lt;span style=&apos;color:%1&apos;&gt;- -&lt;/span&gt; ±Φ = %2</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;- -&lt;/span&gt; ±Φ = %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(S is 0: not a sliding-mode controller)</source>
        <translation>（S 為 0：不是滑動模式控制器）</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>&lt;span style=&apos;color:#a8c8e0&apos;&gt;━━&lt;/span&gt; faded: previous run</source>
        <translation>&lt;span style=&apos;color:#a8c8e0&apos;&gt;━━&lt;/span&gt; 淡色：上一次模擬</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;span style=&apos;background:#e4e4e4&apos;&gt;&amp;nbsp;&amp;nbsp;&amp;nbsp;&lt;/span&gt; U-turn (headland)</source>
        <translation>&lt;span style=&apos;background:#e4e4e4&apos;&gt;&amp;nbsp;&amp;nbsp;&amp;nbsp;&lt;/span&gt; 迴轉（田頭）</translation>
    </message>
    <message>
        <location line="+103"/>
        <location line="+13"/>
        <location line="+14"/>
        <location line="+40"/>
        <source>Cannot write %1: %2.</source>
        <translation>無法寫入 %1：%2。</translation>
    </message>
    <message>
        <location line="-51"/>
        <source>Cannot encode the plot as PNG (%1 x %2 pixels).</source>
        <translation>無法將圖表編碼為 PNG（%1 x %2 像素）。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Cannot start a PDF page for the plot.</source>
        <translation>無法為圖表建立 PDF 頁面。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>There is no simulated run to export yet.</source>
        <translation>目前還沒有可匯出的模擬結果。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>PNG images (*.png)</source>
        <translation>PNG 圖片 (*.png)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF 文件 (*.pdf)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV tables (*.csv)</source>
        <translation>CSV 表格 (*.csv)</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+8"/>
        <source>Export plot</source>
        <translation>匯出圖表</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Saved %1.</source>
        <translation>已儲存 %1。</translation>
    </message>
</context>
<context>
    <name>sp::SimulationView</name>
    <message>
        <location filename="../widgets/simview/sim_settings.cpp" line="+10"/>
        <source>BSMC</source>
        <translation>BSMC</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feed-forward only</source>
        <translation>僅前饋</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pure pursuit</source>
        <translation>純追蹤（Pure pursuit）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stanley</source>
        <translation>Stanley</translation>
    </message>
    <message>
        <location filename="../widgets/simview/simulation_view.cpp" line="+63"/>
        <source>Follow robot</source>
        <translation>跟隨機器人</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Simulating...</source>
        <translation>模擬中...</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Metrics</source>
        <translation>指標</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Baseline:</source>
        <translation>基準：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A controller with its default gains to compare with, on the same path and disturbances</source>
        <translation>用來比較的控制器，使用預設增益，路徑與擾動相同</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>Run</source>
        <translation>執行</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Play the run (Space)</source>
        <translation>播放模擬（空白鍵）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pause</source>
        <translation>暫停</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pause the playback (Space)</source>
        <translation>暫停播放（空白鍵）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step</source>
        <translation>單步</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Forward %1 s of run time, paused</source>
        <translation>前進 %1 s 的模擬時間並暫停</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Restart</source>
        <translation>重新開始</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Back to t = 0 s and play</source>
        <translation>回到 t = 0 s 並播放</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Playback speed: seconds of run time per second</source>
        <translation>播放速度：每秒播放的模擬秒數</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Keep the robot in the middle of the map</source>
        <translation>讓機器人保持在地圖中央</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Time in the run: drag to scrub</source>
        <translation>模擬時間：拖曳可快速瀏覽</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>t = 0000.0 s / 0000.0 s</source>
        <translation>t = 0000.0 s / 0000.0 s</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>The simulation failed: %1</source>
        <translation>模擬失敗：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The simulation failed.</source>
        <translation>模擬失敗。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The baseline run failed: %1</source>
        <translation>基準模擬失敗：%1</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>The path is being planned; the simulation follows when it is in.</source>
        <translation>正在規劃路徑；完成後再進行模擬。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Nothing to simulate: the path could not be planned. %1 Fix it in the Plan view.</source>
        <translation>沒有可模擬的內容：路徑無法規劃。%1 請在規劃畫面中修正。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Nothing to simulate: there is no planned path yet. Import or add anchors in the Plan view.</source>
        <translation>沒有可模擬的內容：還沒有規劃路徑。請在規劃畫面中匯入或新增測量點。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The disturbances are not valid: %1</source>
        <translation>擾動設定無效：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The controller gains are not valid: %1</source>
        <translation>控制器增益無效：%1</translation>
    </message>
    <message>
        <location line="+89"/>
        <source>t = %1 s / %2 s</source>
        <translation>t = %1 s / %2 s</translation>
    </message>
</context>
<context>
    <name>sp::Simulator</name>
    <message>
        <location filename="../core/sim/sim_config.cpp" line="+26"/>
        <source>The %1 (%2) must be finite and %3; it is %4%5.</source>
        <translation>%1（%2）必須是有限數值且%3；目前為 %4%5。</translation>
    </message>
    <message>
        <location filename="../core/sim/simulator.cpp" line="+61"/>
        <source>The footprint&apos;s %1 (%2 %3) differs from the simulated vehicle&apos;s (%4 %3); copy the footprint into the simulation settings first.</source>
        <translation>車輛外廓的%1（%2 %3）與模擬車輛的（%4 %3）不同；請先將外廓複製到模擬設定中。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The path has no segments to simulate.</source>
        <translation>路徑沒有可模擬的段落。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The path has %1 spline segments but %2 segment roles and %3 segment rows.</source>
        <translation>路徑有 %1 個雲形曲線段落，卻有 %2 個段落角色與 %3 個段落所屬行。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The path has %1 spline segments but %2 segment directions (reverse flags).</source>
        <translation>路徑有 %1 個雲形曲線路段，卻有 %2 個路段方向（倒車旗標）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Path segment %1 refers to row %2, but the field has %3 rows.</source>
        <translation>路徑段落 %1 指向第 %2 行，但田區只有 %3 行。</translation>
    </message>
    <message>
        <location line="+122"/>
        <source>The control period (%1 s) must be a whole number of plant steps of %2 s.</source>
        <translation>控制週期（%1 s）必須是模型步長 %2 s 的整數倍。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The GNSS latency (%1 s) plus the fix period (%2 s) spans %3 control periods of %4 s, more than the estimator&apos;s buffer of %5 odometry samples.</source>
        <translation>GNSS 延遲（%1 s）加上定位週期（%2 s）跨越 %3 個 %4 s 的控制週期，超過估測器 %5 筆里程計樣本的緩衝。</translation>
    </message>
    <message>
        <location line="+119"/>
        <source>The simulation was stopped at t = %1 s of %2 s, before its end.</source>
        <translation>模擬在 t = %1 s（共 %2 s）時被中止，未跑完。</translation>
    </message>
</context>
<context>
    <name>sp::TuningPanel</name>
    <message>
        <location filename="../widgets/simview/tuning_panel.cpp" line="+45"/>
        <location line="+90"/>
        <source>Ideal (no disturbances)</source>
        <translation>理想（無擾動）</translation>
    </message>
    <message>
        <location line="-85"/>
        <source>Controller</source>
        <translation>控制器</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The path-tracking controller to simulate</source>
        <translation>要模擬的路徑追蹤控制器</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>C1</source>
        <translation>C1</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+2"/>
        <location line="+2"/>
        <source> 1/s</source>
        <translation> 1/s</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>C1 (1/s): how fast the position error is asked to decay, e2 = e1&apos; + C1 e1 (eq. 21); default %1</source>
        <translation>C1 (1/s)：要求位置誤差衰減的快慢，e2 = e1&apos; + C1 e1（式 21）；預設 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>h</source>
        <translation>h</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>h (1/s): reaching gain of S&apos; = -h S - rho sat(S/Phi); default %1</source>
        <translation>h (1/s)：S&apos; = -h S - rho sat(S/Phi) 的趨近增益；預設 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>k (1/s): weight of e1 in S = k e1 + e2 (eq. 25); default %1</source>
        <translation>k (1/s)：e1 在 S = k e1 + e2 中的權重（式 25）；預設 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ρ̄</source>
        <translation>ρ̄</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rho_bar (m/s², rad/s² for heading): switching gain, above the disturbance it must reject (a 2 % cross slope gives 0.196 m/s²); default %1</source>
        <translation>rho_bar（m/s²，航向為 rad/s²）：切換增益，須大於要抑制的擾動（2 % 橫坡約為 0.196 m/s²）；預設 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Φ</source>
        <translation>Φ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phi (m/s, rad/s for heading): boundary layer of sat(S/Phi); wider is smoother, narrower tracks closer; default %1</source>
        <translation>Phi（m/s，航向為 rad/s）：sat(S/Phi) 的邊界層；越寬越平順，越窄追蹤越貼近；預設 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The gains apply to BSMC only.</source>
        <translation>這些增益只適用於 BSMC。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Vehicle model (Table I)</source>
        <translation>車輛模型（表 I）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The nominal model the controller is built with; the plant differs from it by the mismatch. Track, wheelbase, body length and steering limit come from the plan&apos;s parameters.</source>
        <translation>控制器所用的標稱模型；實際車輛與它相差「模型誤差」的比例。輪距、軸距、車身長度與轉向角上限取自規劃參數。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Mass m of the robot, kilograms</source>
        <translation>機器人的質量 m，公斤</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+57"/>
        <source>Mass m</source>
        <translation>質量 m</translation>
    </message>
    <message>
        <location line="-56"/>
        <source> kg·m²</source>
        <translation> kg·m²</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Yaw moment of inertia I_z about the centre of gravity, kilogram square metres</source>
        <translation>繞重心的偏航轉動慣量 I_z，公斤·平方公尺</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+55"/>
        <source>Yaw inertia I_z</source>
        <translation>偏航慣量 I_z</translation>
    </message>
    <message>
        <location line="-54"/>
        <location line="+3"/>
        <source> N/rad</source>
        <translation> N/rad</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Cornering stiffness C_α of the front axle, newtons per radian</source>
        <translation>前軸的轉彎剛性 C_α，牛頓／弳</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+52"/>
        <source>C_α front</source>
        <translation>前軸 C_α</translation>
    </message>
    <message>
        <location line="-51"/>
        <source>Cornering stiffness C_α of the rear axle, newtons per radian</source>
        <translation>後軸的轉彎剛性 C_α，牛頓／弳</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+49"/>
        <source>C_α rear</source>
        <translation>後軸 C_α</translation>
    </message>
    <message>
        <location line="-48"/>
        <source>Tyre-ground friction coefficient μ (dimensionless)</source>
        <translation>輪胎與地面的摩擦係數 μ（無因次）</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+47"/>
        <source>Friction μ</source>
        <translation>摩擦係數 μ</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>Disturbances</source>
        <translation>擾動</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exact state for the controller, no model mismatch, noise, latency, slope or offset</source>
        <translation>控制器取得精確狀態，沒有模型誤差、雜訊、延遲、坡度或偏移</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+13"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>1-sigma GNSS position noise per axis, m (RTK: 0.01 m); the heading noise scales with it</source>
        <translation>每軸 1 個標準差的 GNSS 位置雜訊，m（RTK：0.01 m）；航向雜訊隨之等比例變化</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+33"/>
        <source>GNSS noise</source>
        <translation>GNSS 雜訊</translation>
    </message>
    <message>
        <location line="-32"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Delay from a GNSS fix to the controller, s</source>
        <translation>從 GNSS 定位到控制器收到的延遲，s</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+30"/>
        <source>Latency</source>
        <translation>延遲</translation>
    </message>
    <message>
        <location line="-29"/>
        <location line="+4"/>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Plant-model mismatch, %: the plant is this much heavier and grips this much less than the controller believes</source>
        <translation>受控體模型誤差，%：實際車輛比控制器所認定的重這麼多、抓地力也低這麼多</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+26"/>
        <source>Mismatch</source>
        <translation>模型誤差</translation>
    </message>
    <message>
        <location line="-25"/>
        <source>Cross slope, % (rise over run); positive pushes the robot east (+x)</source>
        <translation>橫坡，%（高差比水平距）；正值把機器人往東（+x）推</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+24"/>
        <source>Slope</source>
        <translation>橫坡</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Initial lateral offset from the path&apos;s start, m, positive to the left</source>
        <translation>相對路徑起點的初始側向偏移，m，向左為正</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+21"/>
        <source>Start offset</source>
        <translation>起始偏移</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>Seed of the sensor noise: the same seed gives the same run</source>
        <translation>感測雜訊的亂數種子：相同的種子得到相同的模擬</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+20"/>
        <source>Seed</source>
        <translation>亂數種子</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>the controller</source>
        <translation>控制器</translation>
    </message>
</context>
<context>
    <name>sp::UploadDialog</name>
    <message>
        <location filename="../app/desktop/robot/upload_dialog.cpp" line="+44"/>
        <source>Upload mission to robot</source>
        <translation>上傳任務到機器人</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Upload &amp;anyway: I have read the errors in the check report and accept
that the robot may drive over the crop or leave the headland.</source>
        <translation>仍要上傳(&amp;A)：我已看過檢查報告中的錯誤，並接受
機器人可能壓到作物或駛出田頭。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Only needed when a check reports an error.</source>
        <translation>只在檢查回報錯誤時才需要。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Chord tolerance, metres: the largest distance the straight legs between waypoints may have from the planned spline. Smaller means more items.</source>
        <translation>弦距容許值，公尺：航點之間的直線段與規劃雲形曲線之間允許的最大距離。數值越小，項目越多。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Chord &amp;tolerance:</source>
        <translation>弦距容許值(&amp;T)：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source> items</source>
        <translation> 個項目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The most mission items the robot takes, home included (ArduPilot: about 700).</source>
        <translation>機器人可接受的任務項目上限，含起始點（ArduPilot：約 700）。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Item &amp;limit:</source>
        <translation>項目上限(&amp;L)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Also send the mission file by MAVLink FTP (%1)</source>
        <translation>同時以 MAVLink FTP 傳送任務檔（%1）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>After the items are verified, write the mission JSON (with the spline coefficients) to the robot and compare its CRC32. A robot running StripPilot&apos;s controller then drives the exact path.</source>
        <translation>項目驗證後，將任務 JSON（含雲形曲線係數）寫入機器人並比對其 CRC32。執行 StripPilot 控制器的機器人便能走出完全相同的路徑。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Do not compare item 0&apos;s position on read-back (ArduPilot returns its own home)</source>
        <translation>讀回時不比對項目 0 的位置（ArduPilot 會傳回自己的起始點）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ArduPilot answers item 0 with its home position, not the uploaded one; its other fields are still compared.</source>
        <translation>ArduPilot 對項目 0 回覆的是它自己的起始點位置，而非上傳的位置；其他欄位仍會比對。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Mission:</source>
        <translation>任務：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Robot:</source>
        <translation>機器人：</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%v / %m items</source>
        <translation>%v / %m 個項目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Items sent, then items read back and matching</source>
        <translation>已送出的項目，然後是已讀回且相符的項目</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%v / %m bytes</source>
        <translation>%v / %m 位元組</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bytes of the mission file the robot has acknowledged (MAVLink FTP)</source>
        <translation>機器人已確認收到的任務檔位元組數（MAVLink FTP）</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Upload</source>
        <translation>上傳(&amp;U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+159"/>
        <source>Send the items, read them back and compare them</source>
        <translation>送出項目、讀回並比對</translation>
    </message>
    <message>
        <location line="-157"/>
        <source>Cancel Upload</source>
        <translation>取消上傳</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the upload; the robot is told, and the result is &quot;failed&quot;</source>
        <translation>停止上傳；會通知機器人，結果為「失敗」</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Close this window (an upload still running is cancelled)</source>
        <translation>關閉此視窗（仍在進行的上傳會被取消）</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+109"/>
        <source>There is no planned path to upload: %1</source>
        <translation>沒有可上傳的規劃路徑：%1</translation>
    </message>
    <message>
        <location line="-108"/>
        <location line="+109"/>
        <source>open or plan a mission first.</source>
        <translation>請先開啟或規劃任務。</translation>
    </message>
    <message numerus="yes">
        <location line="-101"/>
        <source>The path checks failed: %n error(s). Fix the plan (see the check report), or override below.</source>
        <translation>
            <numerusform>路徑檢查未通過：%n 個錯誤。請修正規劃（見檢查報告），或在下方選擇仍要上傳。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>The path checks passed with %n warning(s).</source>
        <translation>
            <numerusform>路徑檢查通過，有 %n 個警告。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The path checks passed.</source>
        <translation>路徑檢查通過。</translation>
    </message>
    <message numerus="yes">
        <location line="+72"/>
        <source>%n item(s): home, %1 NAV_WAYPOINT and %2 DO_CHANGE_SPEED; the legs stay within %3 m of the spline (largest deviation %4 m).</source>
        <translation>
            <numerusform>%n 個項目：起始點、%1 個 NAV_WAYPOINT 與 %2 個 DO_CHANGE_SPEED；各直線段與雲形曲線的距離都在 %3 m 以內（最大偏差 %4 m）。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>There is no planned path to upload.</source>
        <translation>沒有可上傳的規劃路徑。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>An upload is running.</source>
        <translation>正在上傳。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The path checks failed; tick the override to upload anyway.</source>
        <translation>路徑檢查未通過；勾選「仍要上傳」才能上傳。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not connected to a robot: use Robot &gt; Connect first.</source>
        <translation>尚未連線到機器人：請先使用「機器人 &gt; 連線」。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>system %1, component %2 (%3) on %4</source>
        <translation>系統 %1、元件 %2（%3），於 %4</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cannot upload: %1</source>
        <translation>無法上傳：%1</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>Ready to upload %n item(s).</source>
        <translation>
            <numerusform>準備上傳 %n 個項目。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The mission has no items to upload.</source>
        <translation>任務沒有可上傳的項目。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Starting the upload…</source>
        <translation>正在開始上傳…</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Uploading %n item(s); at most %1 s.</source>
        <translation>
            <numerusform>正在上傳 %n 個項目；最多 %1 s。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Sending items: %1 of %2</source>
        <translation>正在送出項目：%1 / %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reading back and comparing: %1 of %2</source>
        <translation>正在讀回並比對：%1 / %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Sending the mission file by MAVLink FTP: %1 of %2 bytes</source>
        <translation>正在以 MAVLink FTP 傳送任務檔：%1 / %2 位元組</translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>Verified: %n item(s)</source>
        <translation>
            <numerusform>已驗證：%n 個項目</numerusform>
        </translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Failed: %1</source>
        <translation>失敗：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 retries, %2 CRC errors, %3 s</source>
        <translation>重試 %1 次，CRC 錯誤 %2 個，%3 s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Done.</source>
        <translation>完成。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The upload failed.</source>
        <translation>上傳失敗。</translation>
    </message>
</context>
<context>
    <name>sp::Vehicle</name>
    <message>
        <location filename="../core/vehicle/vehicle_params.cpp" line="+26"/>
        <source>The %1 (%2) must be finite and greater than 0%3; it is %4%3.</source>
        <translation>%1（%2）必須是大於 0%3 的有限數值；目前為 %4%3。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>The speed where the low-speed blend starts (lowSpeedBlendStartMps) must be finite and at least 0 m/s; it is %1 m/s.</source>
        <translation>低速混合的起始速度（lowSpeedBlendStartMps）必須是至少 0 m/s 的有限數值；目前為 %1 m/s。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The speed where the low-speed blend ends (lowSpeedBlendEndMps) must be finite and greater than where it starts (%1 m/s); it is %2 m/s.</source>
        <translation>低速混合的結束速度（lowSpeedBlendEndMps）必須是大於起始速度（%1 m/s）的有限數值；目前為 %2 m/s。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The steering angle limit (steerMaxRad) must lie between 0 and 90 deg; it is %1 deg.</source>
        <translation>轉向角極限（steerMaxRad）必須介於 0 與 90 度之間；目前為 %1 度。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The steering lag time constant (steerLagS) must be finite and at least 0 s; it is %1 s.</source>
        <translation>轉向延遲時間常數（steerLagS）必須是至少 0 s 的有限數值；目前為 %1 s。</translation>
    </message>
</context>
<context>
    <name>sp::commands</name>
    <message>
        <location filename="../widgets/document/commands.cpp" line="+98"/>
        <source>There is no anchor number %1; the mission has %2 anchors.</source>
        <translation>沒有第 %1 個測量點；任務共有 %2 個測量點。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Latitude %1° is outside [-90°, 90°].</source>
        <translation>緯度 %1° 超出 [-90°, 90°]。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longitude %1° is outside [-180°, 180°].</source>
        <translation>經度 %1° 超出 [-180°, 180°]。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The anchor height is not a number of metres.</source>
        <translation>測量點的高度不是以公尺為單位的數字。</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Move anchor %1</source>
        <translation>移動測量點 %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>An anchor cannot be inserted at position %1; the mission has %2 anchors.</source>
        <translation>無法在第 %1 個位置插入測量點；任務共有 %2 個測量點。</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+32"/>
        <source>An anchor named %1 already exists.</source>
        <translation>已經有名為 %1 的測量點。</translation>
    </message>
    <message>
        <location line="-29"/>
        <source>added on the map</source>
        <translation>在地圖上新增</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Add anchor %1</source>
        <translation>新增測量點 %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Delete anchor %1</source>
        <translation>刪除測量點 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>An anchor needs a name.</source>
        <translation>測量點必須有名稱。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Rename anchor %1 to %2</source>
        <translation>將測量點 %1 重新命名為 %2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Change field parameters</source>
        <translation>變更田區參數</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Change vehicle parameters</source>
        <translation>變更車輛參數</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The segment time must be a positive number of seconds, not %1 s.</source>
        <translation>路段時間必須是正的秒數，不能是 %1 s。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The row speed must be a positive number of m/s, not %1 m/s.</source>
        <translation>行進速度必須是正的 m/s 數值，不能是 %1 m/s。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The turn speed must be a positive number of m/s, not %1 m/s.</source>
        <translation>迴轉速度必須是正的 m/s 數值，不能是 %1 m/s。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Change timing</source>
        <translation>變更時間設定</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Change path style</source>
        <translation>變更路徑樣式</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A skip pattern skips at least one row, not %1.</source>
        <translation>跳行模式至少要跳過一行，而不是 %1。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Change row order to %1</source>
        <translation>將行駛順序改為 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Change anchor order to %1</source>
        <translation>將測量點配對方式改為 %1</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>The mission has no map frame to change the CRS of.</source>
        <translation>任務沒有地圖座標框架，無法變更其座標參考系統。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Change CRS to %1</source>
        <translation>將座標參考系統變更為 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Change the simulation settings</source>
        <translation>變更模擬設定</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Change %1</source>
        <translation>變更%1</translation>
    </message>
</context>
<context>
    <name>sp::help::HelpWindow</name>
    <message>
        <location filename="../app/desktop/help.cpp" line="-92"/>
        <source>StripPilot manual</source>
        <translation>StripPilot 使用手冊</translation>
    </message>
</context>
</TS>
