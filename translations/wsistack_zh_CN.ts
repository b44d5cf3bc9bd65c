<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN" sourcelanguage="en">
<context>
    <name>RegisteredSections</name>
    <message>
        <location filename="../ui/main/RegisteredSections.cpp" line="+21"/>
        <source>no registration yet</source>
        <translation>尚无配准</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>this slice is not in the registration</source>
        <translation>此切片不在配准中</translation>
    </message>
</context>
<context>
    <name>wsi::ui</name>
    <message>
        <location filename="../ui/main/LaunchOptions.cpp" line="+28"/>
        <source>--roi: a side of %1 px is too small (at least %2 level-0 px)</source>
        <translation>--roi：边长 %1 px 太小（至少 %2 个第 0 层像素）</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>--roi needs a value x,y,w,h[,name]</source>
        <translation>--roi 需要一个值 x,y,w,h[,名称]</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>unknown option %1</source>
        <translation>未知选项 %1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::AlignmentCheckDock</name>
    <message>
        <location filename="../ui/check/AlignmentCheckDock.cpp" line="+14"/>
        <source>Alignment check</source>
        <translation>对齐检查</translation>
    </message>
</context>
<context>
    <name>wsi::ui::AlignmentCheckView</name>
    <message>
        <location filename="../ui/check/AlignmentCheckControls.cpp" line="+41"/>
        <source>The registered ROI to check, or the whole stack at low magnification</source>
        <translation>要检查的已配准 ROI，或低倍率下的整个切片堆栈</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>◀</source>
        <translation>◀</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Previous section (PgUp or [)</source>
        <translation>上一张切片 (PgUp 或 [)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>▶</source>
        <translation>▶</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Next section (PgDn or ])</source>
        <translation>下一张切片 (PgDn 或 ])</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Side by side (S)</source>
        <translation>并排 (S)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Blend (B)</source>
        <translation>混合 (B)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Checkerboard (C)</source>
        <translation>棋盘格 (C)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Difference (D)</source>
        <translation>差值 (D)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flicker (F)</source>
        <translation>闪烁对比 (F)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Blend: weight of this section against the previous one</source>
        <translation>混合：此切片相对于上一张切片的权重</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+38"/>
        <source> px</source>
        <translation> 像素</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>Checkerboard tile size (rendered px)</source>
        <translation>棋盘格方块大小（渲染像素）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Resolution of the ROI render (level-0 px per shown px)</source>
        <translation>ROI 渲染分辨率（每个显示像素对应的第 0 层像素数）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Auto (≤ 2048 px)</source>
        <translation>自动（≤ 2048 像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1:%1</source>
        <translation>1:%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>适应视图</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Fit the image to the view (wheel zooms, drag pans)</source>
        <translation>使图像适应视图（滚轮缩放，拖动平移）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1:1</source>
        <translation>1:1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>One screen pixel per rendered pixel</source>
        <translation>每个渲染像素对应一个屏幕像素</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Detach</source>
        <translation>分离</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show the alignment check in its own large window</source>
        <translation>在单独的大窗口中显示对齐检查</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Edit lumen</source>
        <translation>编辑管腔</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint the lumen mask of this section with the brush (Shift: erase)</source>
        <translation>用画笔绘制此切片的管腔掩膜（Shift：擦除）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eraser</source>
        <translation>橡皮擦</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The brush erases (the same as holding Shift)</source>
        <translation>画笔改为擦除（与按住 Shift 相同）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>radius </source>
        <translation>半径 </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Undo the last stroke (Ctrl+Z in the view)</source>
        <translation>撤销上一笔（在视图中按 Ctrl+Z）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Redo (Ctrl+Shift+Z or Ctrl+Y in the view)</source>
        <translation>重做（在视图中按 Ctrl+Shift+Z 或 Ctrl+Y）</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Register the stack to check the alignment here.</source>
        <translation>请先配准切片堆栈，然后在此检查对齐情况。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Flagged pairs; click one to show it</source>
        <translation>已标记的切片对；单击其中一项即可显示</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../ui/check/AlignmentCheckView.cpp" line="+93"/>
        <source>Whole stack, merged field (low magnification)</source>
        <translation>整个堆栈，合并场（低倍）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole stack, whole-tissue transform (low magnification)</source>
        <translation>整个堆栈，全组织变换（低倍）</translation>
    </message>
    <message>
        <location line="+179"/>
        <source>Rendering section %1…</source>
        <translation>正在渲染切片 %1…</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Section %1 / %2: %3 (green) over %4 (blue)</source>
        <translation>切片 %1 / %2：%3（绿色）叠加于 %4（蓝色）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Section %1 / %2: %3 (the first: nothing to compare with)</source>
        <translation>切片 %1 / %2：%3（第一张切片：无可比较对象）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Pair %1–%2: no flags</source>
        <translation>切片对 %1–%2：无标记</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pair %1–%2: %3</source>
        <translation>切片对 %1–%2：%3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot render section %1: %2</source>
        <translation>无法渲染切片 %1：%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 × %2 px at 1:%3, rendered in %4 ms</source>
        <translation>%1 × %2 像素，1:%3，渲染耗时 %4 毫秒</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Rendering…</source>
        <translation>正在渲染…</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Pair %1–%2 — %3: %4</source>
        <translation>切片对 %1–%2 — %3：%4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No pair is flagged.</source>
        <translation>没有被标记的切片对。</translation>
    </message>
</context>
<context>
    <name>wsi::ui::CoreJob</name>
    <message>
        <location filename="../ui/common/CoreJob.cpp" line="+17"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>unknown error</source>
        <translation>未知错误</translation>
    </message>
</context>
<context>
    <name>wsi::ui::DiceSeries</name>
    <message>
        <location filename="../ui/session/DiceSeries.cpp" line="+70"/>
        <source>segmented</source>
        <translation>分割</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>imported</source>
        <translation>导入</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>drawn</source>
        <translation>手绘</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>generator truth</source>
        <translation>生成器真值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1, edited</source>
        <translation>%1，已编辑</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ExportActions</name>
    <message>
        <location filename="../ui/export/ExportActions.cpp" line="+19"/>
        <source>&amp;Export…</source>
        <translation>导出(&amp;E)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save Screenshot of View…</source>
        <translation>保存视图截图…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the registered stack, transforms, masks or Dice for other tools</source>
        <translation>导出已配准的切片堆栈、变换、掩膜或 Dice，供其他工具使用</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Save Screenshot of View</source>
        <translation>保存视图截图</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG image (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save Screenshot</source>
        <translation>保存截图</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1: cannot write the file</source>
        <translation>%1：无法写入文件</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ExportDialog</name>
    <message>
        <location filename="../ui/export/ExportDialog.cpp" line="+37"/>
        <location line="+2"/>
        <source>Export</source>
        <comment>window title</comment>
        <translation>导出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The folder %1 already has files. Write the export into it? Files with the same names are replaced.</source>
        <translation>文件夹 %1 中已有文件。仍要导出到该文件夹吗？同名文件将被替换。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Exporting %1</source>
        <translation>正在导出 %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Registered ROI stack</source>
        <translation>已配准的 ROI 切片堆栈</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole registered stack</source>
        <translation>整个已配准切片堆栈</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Transforms (transforms.json)</source>
        <translation>变换（transforms.json）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>elastix/transformix TransformParameters</source>
        <translation>elastix/transformix TransformParameters 文件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Registered lumen masks</source>
        <translation>已配准的管腔掩膜</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dice report (CSV)</source>
        <translation>Dice 报告（CSV）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>QuPath annotations (GeoJSON per slide: ROI boxes, lumen outlines)</source>
        <translation>QuPath 标注（每张切片一个 GeoJSON：ROI 框、管腔轮廓）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Merged field (displacement images, elastix DeformationFieldTransform)</source>
        <translation>合并场（位移图像，elastix DeformationFieldTransform）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Merged field (every ROI, smooth in between)</source>
        <translation>合并场（每个 ROI，之间平滑）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole-tissue transform</source>
        <translation>全组织变换</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the whole registered stack carries each section into the reference frame: one smooth field that equals each ROI&apos;s transform over its box, or the single whole-tissue transform</source>
        <translation>整个配准堆栈如何把每个切片映射到参考坐标系：一个在每个 ROI 框内等于该 ROI 变换的平滑场，或单一的全组织变换</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>TIFF stack (ImageJ/Fiji)</source>
        <translation>TIFF 切片堆栈（ImageJ/Fiji）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OME-TIFF</source>
        <translation>OME-TIFF</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>All ROIs (elastix, masks, Dice, GeoJSON)</source>
        <translation>所有 ROI（elastix、掩膜、Dice、GeoJSON）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Level-0 pixels per exported pixel (1 = full resolution)</source>
        <translation>每个导出像素对应的第 0 层像素数（1 = 全分辨率）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> µm</source>
        <translation> µm</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export</source>
        <comment>form label: what to export</comment>
        <translation>导出内容</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Format</source>
        <translation>格式</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sections mapped by</source>
        <translation>切片映射方式</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Downsample</source>
        <translation>降采样倍数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Section thickness</source>
        <translation>切片厚度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Folder</source>
        <translation>文件夹</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export</source>
        <comment>button: start the export</comment>
        <translation>导出</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>No lumen masks yet: segment or import them first.</source>
        <translation>尚无管腔掩膜：请先分割或导入管腔掩膜。</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Export into folder</source>
        <translation>导出到文件夹</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Exporting…</source>
        <translation>正在导出…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Exported %n file(s) to %1 in %2 s.</source>
        <translation>
            <numerusform>已在 %2 秒内将 %n 个文件导出到 %1。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Cancelled; nothing was written.</source>
        <translation>已取消；未写入任何内容。</translation>
    </message>
</context>
<context>
    <name>wsi::ui::GeoJsonImport</name>
    <message numerus="yes">
        <location filename="../ui/lumen/GeoJsonImport.cpp" line="+49"/>
        <source>  %n shape(s) that are not polygons were skipped</source>
        <translation>
            <numerusform>  跳过了 %n 个非多边形的形状</numerusform>
        </translation>
    </message>
    <message>
        <location line="+36"/>
        <source>  the outline “%1” on %2 lies in no ROI: ignored</source>
        <translation>  %2 上的轮廓“%1”不在任何 ROI 内：已忽略</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1: no slide of that name in the stack: skipped</source>
        <translation>%1：切片堆栈中没有同名切片：已跳过</translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>%1 → section %2 (%3): %n ROI box(es), </source>
        <translation>
            <numerusform>%1 → 切片 %2（%3）：%n 个 ROI 框，</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n lumen outline(s)</source>
        <translation>
            <numerusform>%n 个管腔轮廓</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>  %n ROI outline(s) off the reference slide ignored (ROIs are drawn on the reference)</source>
        <translation>
            <numerusform>  忽略了参考切片之外的 %n 个 ROI 轮廓（ROI 绘制在参考切片上）</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Lumen outlines need a registration: register first, then import them.</source>
        <translation>管腔轮廓需要配准结果：请先配准，再导入。</translation>
    </message>
</context>
<context>
    <name>wsi::ui::HelpMenu</name>
    <message>
        <location filename="../ui/help/HelpMenu.cpp" line="+40"/>
        <source>&lt;h3&gt;WSIStack %1&lt;/h3&gt;&lt;p&gt;Regional registration of serial whole-slide image stacks around a vessel, the alignment check, the lumen in 3D and the exports for Fiji, QuPath and ParaView.&lt;/p&gt;&lt;p&gt;Built with Qt %2 (running on %3), OpenCV %4, VTK %5.&lt;/p&gt;&lt;p&gt;The method: Paknezhad et al., “Regional Registration of Whole Slide Image Stacks Containing Highly Deformed Artefacts”.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;WSIStack %1&lt;/h3&gt;&lt;p&gt;围绕血管对连续全切片图像堆栈进行区域配准，提供对齐检查、三维管腔以及面向 Fiji、QuPath 和 ParaView 的导出。&lt;/p&gt;&lt;p&gt;使用 Qt %2 构建（运行于 %3），OpenCV %4，VTK %5。&lt;/p&gt;&lt;p&gt;方法：Paknezhad 等，“Regional Registration of Whole Slide Image Stacks Containing Highly Deformed Artefacts”。&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>WSIStack User Guide</source>
        <translation>WSIStack 用户指南</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;User Guide</source>
        <translation>用户指南(&amp;U)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>User Guide</source>
        <translation>用户指南</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The user guide is not installed. It is docs/user-guide.md in the sources, or /usr/share/doc/wsistack/user-guide.md with the package.</source>
        <translation>未安装用户指南。它位于源代码的 docs/user-guide.md，或随软件包安装在 /usr/share/doc/wsistack/user-guide.md。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;About WSIStack</source>
        <translation>关于 WSIStack(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About WSIStack</source>
        <translation>关于 WSIStack</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About &amp;Qt</source>
        <translation>关于 Qt(&amp;Q)</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ImportActions</name>
    <message>
        <location filename="../ui/lumen/ImportActions.cpp" line="+20"/>
        <source>Import &amp;Lumen Masks…</source>
        <translation>导入管腔掩膜(&amp;L)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Import &amp;QuPath Annotations (GeoJSON)…</source>
        <translation>导入 QuPath 标注(&amp;Q)（GeoJSON）…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lumen masks drawn elsewhere, one image per section, for the registered ROIs</source>
        <translation>在别处绘制的管腔掩膜，每个切片一张图像，用于已配准的 ROI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rectangles of the reference slide become ROIs; polygons become lumen masks</source>
        <translation>参考切片上的矩形成为 ROI；多边形成为管腔掩膜</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Import QuPath Annotations</source>
        <translation>导入 QuPath 标注</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>QuPath annotations, one file per slide</source>
        <translation>QuPath 标注，每张切片一个文件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GeoJSON (*.geojson *.json);;All files (*)</source>
        <translation>GeoJSON (*.geojson *.json);;所有文件 (*)</translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>Importing %n GeoJSON file(s)…</source>
        <translation>
            <numerusform>正在导入 %n 个 GeoJSON 文件…</numerusform>
        </translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Nothing was imported: %1</source>
        <translation>未导入任何内容：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The import was cancelled; nothing changed.</source>
        <translation>导入已取消；没有任何更改。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The result changed meanwhile: the outlines were not used.</source>
        <translation>结果在此期间已更改：未使用这些轮廓。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>QuPath annotations imported</source>
        <translation>已导入 QuPath 标注</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Language</name>
    <message>
        <location filename="../ui/main/Language.cpp" line="+67"/>
        <source>&amp;Settings</source>
        <translation>设置(&amp;S)</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>System</source>
        <translation>跟随系统</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The language will change the next time WSIStack starts.</source>
        <translation>语言将在下次启动 WSIStack 时更改。</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Magnification</name>
    <message>
        <location filename="../ui/view/Magnification.cpp" line="+17"/>
        <source>%1×</source>
        <comment>objective magnification</comment>
        <translation>%1×</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MainActions</name>
    <message>
        <location filename="../ui/main/MainActions.cpp" line="+27"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Folder…</source>
        <translation>打开文件夹(&amp;F)…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open F&amp;iles…</source>
        <translation>打开文件(&amp;I)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Recent Stacks</source>
        <translation>最近的切片堆栈(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+7"/>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location line="-6"/>
        <location line="+8"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>&amp;Undo %1</source>
        <translation>撤销 %1(&amp;U)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo %1</source>
        <translation>重做 %1(&amp;R)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;ROI Tool</source>
        <translation>ROI 工具(&amp;R)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Draw, move and resize ROIs (R)</source>
        <translation>绘制、移动感兴趣区域 (ROI) 并调整其大小 (R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Delete ROI</source>
        <translation>删除 ROI(&amp;D)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Use Current Slice as Re&amp;ference</source>
        <translation>将当前切片设为参考(&amp;F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Register the stack onto the current slice; the ROIs are drawn on it (Ctrl+R)</source>
        <translation>将切片堆栈配准到当前切片；ROI 绘制在该切片上（Ctrl+R）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom &amp;In</source>
        <translation>放大(&amp;I)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zoom &amp;Out</source>
        <translation>缩小(&amp;O)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Actual Size</source>
        <translation>实际大小(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Fit to Window</source>
        <translation>适应窗口(&amp;F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Next Slice</source>
        <translation>下一张切片(&amp;N)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Previous Slice</source>
        <translation>上一张切片(&amp;P)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Registered Sections</source>
        <translation>配准后的切片(&amp;R)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Show every section in the reference frame, through its merged field (each ROI&apos;s transform over its box, smooth in between); off: the original slides</source>
        <translation>通过合并场在参考坐标系中显示每个切片（每个 ROI 框内为该 ROI 的变换，之间平滑）；关闭：显示原始切片</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Magnification</source>
        <translation>放大倍率(&amp;M)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>This slide does not record its µm per pixel: no magnification.</source>
        <translation>此切片未记录每像素微米数：无法设置放大倍率。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Show the slide as at %1 (10 µm per screen pixel at 1×)</source>
        <translation>按 %1 显示切片（1× 时每屏幕像素 10 µm）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Scale &amp;Bar</source>
        <translation>比例尺(&amp;B)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Overview</source>
        <translation>概览(&amp;O)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A thumbnail of the whole slide with the visible part framed; click it to move</source>
        <translation>整张切片的缩略图，框出可见部分；点击可移动视图</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1 files in %2</source>
        <translation>%2 中的 %1 个文件</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MainWindow</name>
    <message>
        <location filename="../ui/main/MainWindow.cpp" line="+41"/>
        <location line="+134"/>
        <source>WSIStack</source>
        <translation>WSIStack</translation>
    </message>
    <message>
        <location line="-130"/>
        <source>Work is running</source>
        <translation>任务正在运行</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cannot read tiles: %1</source>
        <translation>无法读取图块：%1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Slices</source>
        <translation>切片</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>ROIs (level-0 px of the reference slice)</source>
        <translation>ROI（参考切片第 0 层像素）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ROIs</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Cannot open the stack</source>
        <translation>无法打开切片堆栈</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>WSIStack — %1</source>
        <translation>WSIStack — %1</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1
Usage: wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…</source>
        <translation>%1
用法：wsistack [目录 | 文件…] [--roi x,y,w,h[,名称]]…</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Cannot open this slice:
%1</source>
        <translation>无法打开此切片：
%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the registration is out of date</source>
        <translation>配准已过期</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>registered</source>
        <translation>已配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>original: %1</source>
        <translation>原始：%1</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Opening another stack</source>
        <translation>打开另一个切片堆栈</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Quitting</source>
        <translation>退出</translation>
    </message>
    <message>
        <location line="-59"/>
        <source>Open a folder of slides</source>
        <translation>打开切片文件夹</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Open slide files</source>
        <translation>打开切片文件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slides (*.svs *.tif *.tiff *.ndpi *.vms *.vmu *.scn *.mrxs *.bif *.svslide *.png *.jpg *.jpeg);;All files (*)</source>
        <translation>切片 (*.svs *.tif *.tiff *.ndpi *.vms *.vmu *.scn *.mrxs *.bif *.svslide *.png *.jpg *.jpeg);;所有文件 (*)</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MaskEditor</name>
    <message>
        <location filename="../ui/check/MaskEditor.cpp" line="+15"/>
        <source>Erase lumen</source>
        <translation>擦除管腔</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Paint lumen</source>
        <translation>绘制管腔</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MaskImportDialog</name>
    <message>
        <location filename="../ui/lumen/MaskImportDialog.cpp" line="+25"/>
        <source>Import Lumen Masks</source>
        <translation>导入管腔掩膜</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>From a folder</source>
        <translation>从文件夹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These files, one per section in stack order</source>
        <translation>这些文件，按堆栈顺序每个切片一个</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no files chosen</source>
        <translation>未选择文件</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>{stem}: slide file name without extension, {index}: position in the stack (1-based), {index0}: 0-based, {index2}/{index3}: zero-padded, {roi}: ROI name; order: the folder&apos;s images in natural order, one per section</source>
        <translation>{stem}：不含扩展名的切片文件名，{index}：在堆栈中的位置（从 1 开始），{index0}：从 0 开始，{index2}/{index3}：补零，{roi}：ROI 名称；order：文件夹中的图像按自然顺序，每个切片一张</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Whole slide (any resolution; scaled to level 0)</source>
        <translation>整张切片（任意分辨率；缩放到第 0 层）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The ROI box of the registered stack</source>
        <translation>已配准堆栈的 ROI 框</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Every ROI</source>
        <translation>所有 ROI</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Folder</source>
        <translation>文件夹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>File names</source>
        <translation>文件名</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Files</source>
        <translation>文件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Masks cover</source>
        <translation>掩膜覆盖</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The report of the import: which file each section got.</source>
        <translation>导入报告：每个切片得到了哪个文件。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Import</source>
        <translation>导入</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Folder of lumen masks</source>
        <translation>管腔掩膜所在文件夹</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Lumen masks, in section order</source>
        <translation>按切片顺序的管腔掩膜</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Images (*.png *.tif *.tiff);;All files (*)</source>
        <translation>图像 (*.png *.tif *.tiff);;所有文件 (*)</translation>
    </message>
    <message numerus="yes">
        <location line="+12"/>
        <source>%n file(s), the first %1</source>
        <translation>
            <numerusform>%n 个文件，第一个为 %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Importing…</source>
        <translation>正在导入…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Cancelled; the masks are as they were.</source>
        <translation>已取消；掩膜保持不变。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Nothing was imported: %1</source>
        <translation>未导入任何内容：%1</translation>
    </message>
    <message numerus="yes">
        <location line="+12"/>
        <source>Imported the masks of %n ROI(s); their Dice is in the Results tab.</source>
        <translation>
            <numerusform>已导入 %n 个 ROI 的掩膜；其 Dice 见“结果”选项卡。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The result changed during the import: the masks were not used.</source>
        <translation>导入期间结果已更改：未使用这些掩膜。</translation>
    </message>
</context>
<context>
    <name>wsi::ui::OverviewNavigator</name>
    <message>
        <location filename="../ui/view/OverviewNavigator.cpp" line="+15"/>
        <source>Overview: click or drag to move the view</source>
        <translation>概览：点击或拖动以移动视图</translation>
    </message>
</context>
<context>
    <name>wsi::ui::PairFlags</name>
    <message>
        <location filename="../ui/common/PairFlags.cpp" line="+24"/>
        <source>few matches at level %1: %2</source>
        <translation>第 %1 层匹配过少：%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>inconsistent with the skip pairs: %1</source>
        <translation>与跳对不一致：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>box check: %1</source>
        <translation>框检查：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+103"/>
        <source>tissue check: %1</source>
        <translation>组织检查：%1</translation>
    </message>
    <message>
        <location line="-101"/>
        <source>regional: %1</source>
        <translation>区域：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>regional level %1 kept the incoming estimate: %2</source>
        <translation>区域配准第 %1 层保留了输入的估计：%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>regional stage failed</source>
        <translation>区域配准阶段失败</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>failed: %1</source>
        <translation>失败：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>low whole-tissue confidence (%1)</source>
        <translation>全组织配准置信度低（%1）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>whole-tissue fallback: %1</source>
        <translation>全组织配准回退：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fallback: %1</source>
        <translation>回退：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>fine stage kept the regional result: %1</source>
        <translation>精细配准阶段保留了区域配准结果：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fallback</source>
        <translation>回退</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>low confidence</source>
        <translation>置信度低</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>few matches</source>
        <translation>匹配过少</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dice drop</source>
        <translation>Dice 骤降</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inconsistent</source>
        <translation>不一致</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>misaligned</source>
        <translation>未对齐</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>deformed</source>
        <translation>变形</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Dice %1, median %2 (%3)</source>
        <translation>Dice %1，中位数 %2（%3）</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>kept</source>
        <translation>保留</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 %</source>
        <translation>%1%</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>level %1: %2 matches of %3 / %4 key points, %5 proposals, %6 % agree</source>
        <translation>第 %1 层：%3 / %4 个关键点中 %2 个匹配，%5 个候选，%6% 一致</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>registered on %1 × %2 px around the box</source>
        <translation>在框周围 %1 × %2 px 上配准</translation>
    </message>
    <message numerus="yes">
        <location line="+6"/>
        <source>still apart after registration: %1 px (median of %n block(s)), %2 px at most</source>
        <translation>
            <numerusform>配准后仍相差：%1 px（%n 个块的中位数），最多 %2 px</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>tissue check: an affine fit moves the box&apos;s central half %1 px from this result</source>
        <translation>组织检查：仿射拟合使框的中央一半相对此结果移动 %1 px</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ParamLabels</name>
    <message>
        <location filename="../ui/register/ParamLabels.cpp" line="+11"/>
        <source>Analysis max side</source>
        <translation>分析图像最大边长</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Coarse angle step deg</source>
        <translation>粗略角度步长（°）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Coarse max side</source>
        <translation>粗略搜索最大边长</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Coarse level scale</source>
        <translation>粗略层级缩放</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cooling</source>
        <translation>冷却系数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cost</source>
        <translation>代价函数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cost max side</source>
        <translation>代价计算最大边长</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Disk radius px</source>
        <translation>圆盘半径（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance penalty</source>
        <translation>距离惩罚</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Enabled</source>
        <translation>启用</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Fine</source>
        <translation>精细配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fine angle step deg</source>
        <translation>精细角度步长（°）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fine candidates</source>
        <translation>精细候选数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>拟合模型</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Guard samples</source>
        <translation>校验采样点数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Histogram bins</source>
        <translation>直方图箱数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inlier tolerance px</source>
        <translation>内点容差（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Iterations</source>
        <translation>迭代次数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keep area fraction</source>
        <translation>保留面积比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Kmeans samples</source>
        <translation>K 均值采样数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Levels</source>
        <translation>层数</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Max jump fraction</source>
        <translation>最大跳变比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max keypoints</source>
        <translation>最大关键点数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Max pair shift fraction</source>
        <translation>每对最大位移比例</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Max matches</source>
        <translation>最大匹配数</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>Candidate max side</source>
        <translation>候选最大边长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Candidates</source>
        <translation>候选数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Channel</source>
        <translation>通道</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cost samples</source>
        <translation>代价计算采样点数</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Estimate hematoxylin</source>
        <translation>估计苏木精</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Eta</source>
        <translation>Eta</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feature min inliers</source>
        <translation>特征最少内点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Feature search</source>
        <translation>特征搜索</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Flag deformation px</source>
        <translation>标记变形 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flag misfit px</source>
        <translation>标记错位 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flag residual px</source>
        <translation>标记残差 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flag shift px</source>
        <translation>标记位移 px</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Mask margin fraction</source>
        <translation>掩膜边距比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max angle deg</source>
        <translation>最大角度（度）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max iterations</source>
        <translation>最大迭代次数</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Max roi side</source>
        <translation>ROI 最大边长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max side</source>
        <translation>最大边长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max side px</source>
        <translation>最大边长（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max step length</source>
        <translation>最大步长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Metric</source>
        <translation>度量</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min area fraction</source>
        <translation>最小面积比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min context px</source>
        <translation>最小上下文 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min matches</source>
        <translation>最少匹配数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min optical density</source>
        <translation>最小光密度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min separation deg</source>
        <translation>最小间隔（度）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min sweeps</source>
        <translation>最少扫描次数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min whole tissue confidence</source>
        <translation>整体组织最低置信度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Misfit min response</source>
        <translation>错位最小相关</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mu</source>
        <translation>μ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neighbours</source>
        <translation>邻域</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Percentile</source>
        <translation>百分位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phases</source>
        <translation>阶段数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Preprocess</source>
        <translation>预处理</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pyramid levels</source>
        <translation>金字塔层数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ratio test</source>
        <translation>比率检验</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference</source>
        <translation>参考</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference side</source>
        <translation>参考边长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refine</source>
        <translation>细化</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refine candidates</source>
        <translation>细化候选数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refine inliers</source>
        <translation>细化内点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refine max side</source>
        <translation>细化最大边长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regional</source>
        <translation>区域配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regional enabled</source>
        <translation>启用区域配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reuse fixed images</source>
        <translation>复用固定切片的图像</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reuse max shift fraction</source>
        <translation>复用的最大位移比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Robust scale px</source>
        <translation>稳健尺度 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples</source>
        <translation>采样数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Search</source>
        <translation>搜索</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Segment</source>
        <translation>分割</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Selection</source>
        <translation>选择</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Separation deg</source>
        <translation>间隔角度（°）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift contrast threshold</source>
        <translation>SIFT 对比度阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift edge threshold</source>
        <translation>SIFT 边缘阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift octave layers</source>
        <translation>SIFT 每组层数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift sigma</source>
        <translation>SIFT sigma</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sift upsample</source>
        <translation>SIFT 上采样</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sigma px</source>
        <translation>Sigma（像素）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skip levels</source>
        <translation>跳对层数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skip pairs</source>
        <translation>跳对</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Skip weight</source>
        <translation>跳对权重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Spatial weight</source>
        <translation>空间权重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stack</source>
        <translation>堆栈</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain</source>
        <translation>染色</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain gate</source>
        <translation>染色校验</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain gate min similarity</source>
        <translation>染色校验最小相似度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain gate tolerance</source>
        <translation>染色校验容差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stain search</source>
        <translation>染色搜索</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step a</source>
        <translation>步长 a</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step alpha</source>
        <translation>步长 alpha</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sweeps</source>
        <translation>扫描次数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Texture search</source>
        <translation>纹理搜索</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tissue check</source>
        <translation>组织检查</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tissue min od</source>
        <translation>组织最小光密度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tissue threshold</source>
        <translation>组织阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whole tissue</source>
        <translation>全组织</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Work max side</source>
        <translation>工作图像最大边长</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ParamsDialog</name>
    <message>
        <location filename="../ui/register/ParamsDialog.cpp" line="+70"/>
        <source>Registration parameters</source>
        <translation>配准参数</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Defaults</source>
        <translation>默认值</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Please correct these parameters:</source>
        <translation>请更正以下参数：</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ProjectController</name>
    <message>
        <location filename="../ui/project/ProjectController.cpp" line="+33"/>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The project “%1” has unsaved changes.</source>
        <translation>项目“%1”有未保存的更改。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Do you want to save them?</source>
        <translation>是否保存这些更改？</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>WSIStack projects (*.wsiproj);;JSON files (*.json);;All files (*)</source>
        <translation>WSIStack 项目 (*.wsiproj);;JSON 文件 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save Project As</source>
        <translation>项目另存为</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open Project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Open &amp;Project…</source>
        <translation>打开项目(&amp;P)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recent Pro&amp;jects</source>
        <translation>最近的项目(&amp;J)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save Project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save Project &amp;As…</source>
        <translation>项目另存为(&amp;A)…</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 (not saved as a project)</source>
        <translation>%1（未保存为项目）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>WSIStack[*]</source>
        <translation>WSIStack[*]</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>WSIStack — %1[*]</source>
        <translation>WSIStack — %1[*]</translation>
    </message>
    <message>
        <location line="+33"/>
        <location line="+24"/>
        <source>Cannot open the project</source>
        <translation>无法打开项目</translation>
    </message>
    <message>
        <location line="-23"/>
        <location line="+24"/>
        <source>Cannot open the project %1:
%2</source>
        <translation>无法打开项目 %1：
%2</translation>
    </message>
    <message>
        <location line="-19"/>
        <source>Slides not found</source>
        <translation>未找到切片文件</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>The project %1 refers to %n slide file(s) that do not exist (moved or renamed?):
%2

Put the slides back or correct their paths in the project file.</source>
        <translation>
            <numerusform>项目 %1 引用了 %n 个不存在的切片文件（是否已被移动或重命名？）：
%2

请将切片文件放回原处，或在项目文件中更正其路径。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Opening a project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Result not restored</source>
        <translation>结果未恢复</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The registration result was not restored: %1.</source>
        <translation>配准结果未恢复：%1。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The project&apos;s reference slice %1 is not included; slice %2 is the reference.</source>
        <translation>项目的参考切片 %1 未被纳入；切片 %2 为参考。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Opened the project %1</source>
        <translation>已打开项目 %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save Project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a stack first: a project records a stack of slides.</source>
        <translation>请先打开一个切片堆栈：项目记录的是一个切片堆栈。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Cannot save the project</source>
        <translation>无法保存项目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cannot save the project %1:
%2</source>
        <translation>无法保存项目 %1：
%2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Project saved to %1</source>
        <translation>项目已保存到 %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/project/ProjectState.cpp" line="+123"/>
        <source>the project has %n active slices</source>
        <translation>
            <numerusform>而项目中有 %n 张活动切片</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>the saved result is for %n slices, %1</source>
        <comment>%1 is &quot;the project has … active slices&quot;</comment>
        <translation>
            <numerusform>保存的结果对应 %n 张切片，%1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the saved result&apos;s slice %1 is %2, the project&apos;s is %3</source>
        <translation>切片 %1 在保存的结果中为 %2，在项目中为 %3</translation>
    </message>
</context>
<context>
    <name>wsi::ui::RegisterPanel</name>
    <message>
        <location filename="../ui/register/RegisterPanel.cpp" line="+17"/>
        <location line="+156"/>
        <source>Register</source>
        <translation>配准</translation>
    </message>
    <message>
        <location line="-155"/>
        <source>Parameters…</source>
        <translation>参数…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Register the stack around the ROIs</source>
        <translation>围绕 ROI 配准切片堆栈</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dice not computed: %1</source>
        <translation>未计算 Dice：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Open a stack first.</source>
        <translation>请先打开一个切片堆栈。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw an ROI on the reference slice first (ROI tool, R).</source>
        <translation>请先在参考切片上绘制 ROI（ROI 工具，R）。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Starting…</source>
        <translation>正在启动…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>Note: %1</source>
        <translation>注意：%1</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Registering</source>
        <translation>正在配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fine registration</source>
        <translation>精细配准</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 of %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 — %2 (%3)</source>
        <translation>%1 — %2（%3）</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Registration failed</source>
        <translation>配准失败</translation>
    </message>
</context>
<context>
    <name>wsi::ui::RegistrationDocks</name>
    <message>
        <location filename="../ui/main/RegistrationDocks.cpp" line="+25"/>
        <source>Register</source>
        <translation>配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Registration finished; saved to %1</source>
        <translation>配准完成；已保存到 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Registration finished, but the autosave failed: %1</source>
        <translation>配准完成，但自动保存失败：%1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ResultsPanel</name>
    <message>
        <location filename="../ui/results/ResultsPanel.cpp" line="+27"/>
        <source>ok</source>
        <translation>正常</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fallback</source>
        <translation>回退</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>skipped</source>
        <translation>已跳过</translation>
    </message>
    <message>
        <location filename="../ui/results/DiceChart.cpp" line="+94"/>
        <location filename="../ui/results/ResultsPanel.cpp" line="+20"/>
        <source>Dice per consecutive pair</source>
        <translation>每对相邻切片的 Dice</translation>
    </message>
    <message>
        <location filename="../ui/results/ResultsPanel.cpp" line="+11"/>
        <source>Pair</source>
        <translation>切片对</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Whole tissue</source>
        <translation>全组织</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Angle (°)</source>
        <translation>角度（°）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Regional</source>
        <translation>区域</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stack residual (px)</source>
        <translation>堆栈残差 (px)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>How far the pair lies from the placement solved over every pair and the skip pairs (Register ▸ Parameters ▸ Stack ▸ Skip pairs); empty when that is off.</source>
        <translation>该切片对与基于所有切片对和跳对联合求解的位置相差多远（配准 ▸ 参数… ▸ 堆栈 ▸ 跳对）；关闭时为空。</translation>
    </message>
    <message>
        <location line="+132"/>
        <source>Skip pair onto slice %1: %2 px from the solution</source>
        <translation>跳对配准到切片 %1：距解 %2 px</translation>
    </message>
    <message numerus="yes">
        <location line="+33"/>
        <source>— Dice drop at pair %1</source>
        <translation>
            <numerusform>— 配对 %1 处 Dice 骤降</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Dice: no lumen masks yet — segment them (3D vessel ▸ Segment lumen) or import them (File ▸ Import Lumen Masks…).</source>
        <translation>Dice：尚无管腔掩膜——请分割（三维血管 ▸ 分割管腔）或导入（文件 ▸ 导入管腔掩膜…）。</translation>
    </message>
    <message>
        <location line="-174"/>
        <source>Fine</source>
        <translation>精细</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flags</source>
        <translation>标记</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Agreement per level</source>
        <translation>各层一致性</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Share of the key-point proposals that agree with the chosen transform, coarse to fine (kept: the level kept the incoming estimate). Hover a cell for the matches per level.</source>
        <translation>与所选变换一致的关键点候选所占比例，由粗到细（保留：该层保留了输入的估计）。将鼠标悬停在单元格上可查看各层匹配数。</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>No registration yet.</source>
        <translation>尚未配准。</translation>
    </message>
    <message>
        <location filename="../ui/results/DiceChart.cpp" line="-69"/>
        <source>consecutive pair (slices)</source>
        <translation>相邻切片对（切片）</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../ui/results/ResultsPanel.cpp" line="+118"/>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <location line="+11"/>
        <location filename="../ui/results/ResultsPanel.cpp" line="-165"/>
        <source>Dice</source>
        <translation>Dice</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Dice drop</source>
        <translation>Dice 骤降</translation>
    </message>
    <message>
        <location filename="../ui/results/ResultsPanel.cpp" line="+116"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message numerus="yes">
        <location line="+36"/>
        <source>%n slices registered onto slice %1 in %2 s</source>
        <translation>
            <numerusform>%n 张切片已在 %2 秒内配准到切片 %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>%1: Dice %2 ± %3 (%n pairs)</source>
        <translation>
            <numerusform>%1：Dice %2 ± %3（%n 对）</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>wsi::ui::RoiListWidget</name>
    <message>
        <location filename="../ui/roi/RoiListWidget.cpp" line="+21"/>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Box (level-0 px)</source>
        <translation>边框（第 0 层像素）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Size</source>
        <translation>尺寸</translation>
    </message>
    <message>
        <location line="+75"/>
        <source>Rename</source>
        <translation>重命名</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
</context>
<context>
    <name>wsi::ui::RoiModel</name>
    <message>
        <location filename="../ui/roi/RoiModel.cpp" line="+18"/>
        <source>Add %1</source>
        <translation>添加 %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Delete %1</source>
        <translation>删除 %1</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>An ROI needs an area inside the slide: this box has none.</source>
        <translation>ROI 需要在切片内有面积：此框没有。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An ROI must be at least %1 × %1 level-0 px: %2 is too small.</source>
        <translation>ROI 至少需要 %1 × %1 个第 0 层像素：%2 太小。</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Change %1</source>
        <translation>修改 %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Rename to %1</source>
        <translation>重命名为 %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>x %1, y %2, %3 × %4 px</source>
        <translation>x %1, y %2, %3 × %4 像素</translation>
    </message>
    <message>
        <location line="-60"/>
        <location line="+65"/>
        <source>%1 × %2 px</source>
        <translation>%1 × %2 像素</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (%2 × %3 µm)</source>
        <translation>%1（%2 × %3 µm）</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SectionRenderer</name>
    <message>
        <location filename="../ui/check/SectionRenderer.cpp" line="+61"/>
        <source>unknown error</source>
        <translation>未知错误</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Session</name>
    <message>
        <location filename="../ui/session/Session.cpp" line="+62"/>
        <source>the order or selection of the slices</source>
        <translation>切片的顺序或选择</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the reference slice</source>
        <translation>参考切片</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the ROIs</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>This result is out of date: %1 changed since it was computed. Register again to update it.</source>
        <translation>此结果已过时：计算后更改了%1。请重新配准以更新。</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+196"/>
        <source>, </source>
        <comment>list separator</comment>
        <translation>、</translation>
    </message>
    <message>
        <location line="-186"/>
        <source>Opening another stack</source>
        <translation>打开另一个切片堆栈</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>An excluded slice cannot be the reference: include it first.</source>
        <translation>被排除的切片不能作为参考：请先将其包含。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Slice %1 is now the reference; the ROIs keep their level-0 coordinates on it.</source>
        <translation>切片 %1 现为参考切片；ROI 在其上保留第 0 层坐标。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 cannot be read: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 cannot be read and was excluded from the stack: %2</source>
        <translation>无法读取 %1，已将其从堆栈中排除：%2</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>A registration of another stack finished; its result was dropped.</source>
        <translation>另一个堆栈的配准已完成；其结果已丢弃。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The new result replaces the previous one; its lumen masks were dropped.</source>
        <translation>新结果取代了之前的结果；之前的管腔掩膜已丢弃。</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Lumen masks made for an earlier result were dropped.</source>
        <translation>为较早结果生成的管腔掩膜已丢弃。</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>a registration</source>
        <translation>配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the lumen segmentation</source>
        <translation>管腔分割</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a mask import</source>
        <translation>掩膜导入</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 is running. %2 cancels it. Go on?</source>
        <translation>%1正在运行。%2将取消它。是否继续？</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>A registration is running on the current slices, reference, ROIs and parameters. Cancel it to make this change?</source>
        <translation>正在使用当前切片、参考、ROI 和参数进行配准。是否取消配准以进行此更改？</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SliceOpener</name>
    <message>
        <location filename="../ui/main/SliceOpener.cpp" line="+25"/>
        <source>unknown error opening %1</source>
        <translation>打开 %1 时发生未知错误</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SlideView</name>
    <message>
        <location filename="../ui/view/SlideView.cpp" line="+321"/>
        <source>Open a folder of slides (Ctrl+O) or drop slides here</source>
        <translation>打开切片文件夹 (Ctrl+O) 或将切片拖放到此处</translation>
    </message>
    <message>
        <location filename="../ui/view/ScaleBar.cpp" line="+33"/>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <source>%1 µm</source>
        <translation>%1 µm</translation>
    </message>
</context>
<context>
    <name>wsi::ui::StatusLabels</name>
    <message>
        <location filename="../ui/main/StatusLabels.cpp" line="+33"/>
        <source>x %1, y %2 px</source>
        <translation>x %1，y %2 px</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 · %2, %3 µm</source>
        <translation>%1 · %2，%3 µm</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Zoom %1 %</source>
        <translation>缩放 %1%</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 µm/px</source>
        <translation>%1 µm/px</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>µm/px unknown</source>
        <translation>µm/px 未知</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Slice %1 / %2</source>
        <translation>切片 %1 / %2</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SuggestSettingsDialog</name>
    <message>
        <location filename="../ui/suggest/SuggestSettingsDialog.cpp" line="+24"/>
        <source>Suggestion Settings</source>
        <translation>建议设置</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>µm</source>
        <translation>µm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>px (level 0)</source>
        <translation>像素（第 0 层）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Smallest lumen &amp;radius:</source>
        <translation>最小管腔半径(&amp;R)：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>At &amp;most this many:</source>
        <translation>最多数量(&amp;M)：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Lowest &amp;score shown:</source>
        <translation>显示的最低评分(&amp;S)：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Also find lumens &amp;full of blood by their wall</source>
        <translation>同时依据血管壁查找充满血液的管腔(&amp;F)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lumens full of plasma or red cells are not pale; a wall denser than the tissue encloses them</source>
        <translation>充满血浆或红细胞的管腔并不淡染；它们被比周围组织更致密的管壁包围</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Defaults</source>
        <translation>默认值</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SuggestionOverlay</name>
    <message>
        <location filename="../ui/suggest/SuggestionOverlay.cpp" line="+60"/>
        <source>%1 · score %2</source>
        <translation>%1 · 评分 %2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 · score %2 · filled lumen</source>
        <translation>%1 · 评分 %2 · 充盈管腔</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ThumbnailStrip</name>
    <message>
        <location filename="../ui/main/ThumbnailStrip.cpp" line="+85"/>
        <source>unknown error</source>
        <translation>未知错误</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>%1
Reference slice: the stack is registered onto it</source>
        <translation>%1
参考切片：切片堆栈配准到该切片</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>Exclude from the stack</source>
        <translation>从切片堆栈中排除</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Include in the stack</source>
        <translation>加入切片堆栈</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Use as Reference Slice</source>
        <translation>设为参考切片</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move left</source>
        <translation>左移</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Move right</source>
        <translation>右移</translation>
    </message>
</context>
<context>
    <name>wsi::ui::TileLoader</name>
    <message>
        <location filename="../ui/view/TileLoader.cpp" line="+78"/>
        <source>unknown error</source>
        <translation>未知错误</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Vessel3DDocks</name>
    <message>
        <location filename="../ui/vessel3d/Vessel3DDocks.cpp" line="+12"/>
        <source>3D vessel</source>
        <translation>三维血管</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselAnalysisPanel</name>
    <message>
        <location filename="../ui/vessel3d/DiameterChart.cpp" line="+49"/>
        <source>along the vessel (µm)</source>
        <translation>沿血管 (µm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>along the vessel (px)</source>
        <translation>沿血管 (px)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>diameter (µm)</source>
        <translation>直径 (µm)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>diameter (px)</source>
        <translation>直径 (px)</translation>
    </message>
    <message>
        <location filename="../ui/vessel3d/VesselAnalysisPanel.cpp" line="+34"/>
        <location line="+96"/>
        <source>The vessels could not be analysed: %1</source>
        <translation>无法分析血管：%1</translation>
    </message>
    <message>
        <location line="-95"/>
        <location line="+99"/>
        <source>Vessel analysis cancelled.</source>
        <translation>血管分析已取消。</translation>
    </message>
    <message>
        <location line="-89"/>
        <location filename="../ui/vessel3d/VesselFiguresTable.cpp" line="+58"/>
        <source>Diameter</source>
        <translation>直径</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Figures</source>
        <translation>数值</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+140"/>
        <source>Analyse</source>
        <translation>分析</translation>
    </message>
    <message>
        <location line="-139"/>
        <source>Centre line, diameter, length, tortuosity and branch points of every ROI&apos;s lumen</source>
        <translation>每个 ROI 管腔的中心线、直径、长度、迂曲度和分支点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the vessel analysis</source>
        <translation>停止血管分析</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export analysis…</source>
        <translation>导出分析…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the figures (JSON, CSV) or the centre lines (VTP)</source>
        <translation>写出数值（JSON、CSV）或中心线（VTP）</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Analysing the vessels…</source>
        <translation>正在分析血管…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cancelling the vessel analysis…</source>
        <translation>正在取消血管分析…</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Analysing %1…</source>
        <translation>正在分析 %1…</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>Analysed %n ROI(s).</source>
        <translation>
            <numerusform>已分析 %n 个 ROI。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Out of date: the masks or the section thickness changed since; analyse again.</source>
        <translation>已过期：掩膜或切片厚度已更改，请重新分析。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Analyse again</source>
        <translation>重新分析</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Vessel analysis: needs lumen masks.</source>
        <translation>血管分析：需要管腔掩膜。</translation>
    </message>
    <message>
        <location line="+35"/>
        <location line="+10"/>
        <source>Export vessel analysis</source>
        <translation>导出血管分析</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Figures and centre lines, JSON + CSV (*.json);;Figures, CSV (*.csv);;Centre lines, VTK XML polydata (*.vtp)</source>
        <translation>数值和中心线，JSON + CSV (*.json);;数值，CSV (*.csv);;中心线，VTK XML 多边形数据 (*.vtp)</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>Exported %n file(s): %1</source>
        <translation>
            <numerusform>已导出 %n 个文件：%1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The analysis could not be written: %1</source>
        <translation>无法写出分析：%1</translation>
    </message>
    <message>
        <location filename="../ui/vessel3d/VesselFiguresTable.cpp" line="-38"/>
        <source>%1 µm²</source>
        <translation>%1 µm²</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 px²</source>
        <translation>%1 px²</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1: not analysed: %2</source>
        <translation>%1：未分析：%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1: length %2 (trunk %3), tortuosity %4, diameter %5 (smallest %6), volume %7</source>
        <translation>%1：长度 %2（主干 %3），迂曲度 %4，直径 %5（最小 %6），体积 %7</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>, surface %1</source>
        <translation>，表面积 %1</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>, %n branch point(s)</source>
        <translation>
            <numerusform>，%n 个分支点</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(µm/px unknown: level-0 px)</source>
        <translation>（µm/px 未知：第 0 层像素）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Length</source>
        <translation>长度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trunk</source>
        <translation>主干</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tortuosity</source>
        <translation>迂曲度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smallest</source>
        <translation>最小</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Volume</source>
        <translation>体积</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Surface</source>
        <translation>表面积</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Branch points</source>
        <translation>分支点</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>not analysed: %1</source>
        <translation>未分析：%1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselDock</name>
    <message>
        <location filename="../ui/vessel3d/VesselDock.cpp" line="+68"/>
        <source> µm</source>
        <translation> µm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distance between consecutive sections</source>
        <translation>相邻切片之间的距离</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export mesh…</source>
        <translation>导出网格…</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+256"/>
        <source>Segment lumen</source>
        <translation>分割管腔</translation>
    </message>
    <message>
        <location line="-255"/>
        <location line="+256"/>
        <source>Find the lumen in every registered section (semi-automatic)</source>
        <translation>在每张已配准切片中查找管腔（半自动）</translation>
    </message>
    <message>
        <location line="-254"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the lumen segmentation; the masks stay as they were</source>
        <translation>停止管腔分割；掩膜保持不变</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Section thickness</source>
        <translation>切片厚度</translation>
    </message>
    <message>
        <location line="+37"/>
        <location line="+133"/>
        <source>Segmenting the lumen…</source>
        <translation>正在分割管腔…</translation>
    </message>
    <message>
        <location line="-124"/>
        <source>Cancelling the lumen segmentation…</source>
        <translation>正在取消管腔分割…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The lumen could not be segmented: %1</source>
        <translation>无法分割管腔：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lumen segmentation cancelled; the masks are as they were.</source>
        <translation>管腔分割已取消；掩膜保持不变。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>Lumen segmented in %n ROI(s).</source>
        <translation>
            <numerusform>已在 %n 个 ROI 中分割管腔。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+11"/>
        <source>no lumen found</source>
        <translation>未找到管腔</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 section %2: %3</source>
        <translation>%1 切片 %2：%3</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Building the 3D surface…</source>
        <translation>正在构建三维表面…</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>stacking the masks</source>
        <translation>堆叠掩膜</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>extracting the surface</source>
        <translation>提取表面</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>smoothing</source>
        <translation>平滑</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simplifying</source>
        <translation>简化</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>shading</source>
        <translation>着色</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Building the 3D surface of %1…</source>
        <translation>正在构建 %1 的三维表面…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Building the 3D surface: %1…</source>
        <translation>正在构建三维表面：%1…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Building the 3D surface of %1: %2…</source>
        <translation>正在构建 %1 的三维表面：%2…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rendering the section images of %1…</source>
        <translation>正在渲染 %1 的切片图像…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Segmenting the lumen: section %1 of %2 (%3)…</source>
        <translation>正在分割管腔：第 %1 / %2 个切片（%3）…</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>%1: no lumen in the masks</source>
        <translation>%1：掩膜中没有管腔</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The 3D surface could not be built: %1</source>
        <translation>无法构建三维表面：%1</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Segment again</source>
        <translation>重新分割</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Segment every ROI again; the masks, including edits, are replaced</source>
        <translation>重新分割每个 ROI；掩膜（包括编辑）将被替换</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No lumen masks yet: segment or import them to see the vessel in 3D.</source>
        <translation>尚无管腔掩膜：请分割或导入管腔掩膜，以查看三维血管。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Register the stack and add lumen masks to see the vessel in 3D.</source>
        <translation>请配准切片堆栈并添加管腔掩膜，以查看三维血管。</translation>
    </message>
    <message>
        <location line="+20"/>
        <location line="+9"/>
        <source>Export mesh</source>
        <translation>导出网格</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>STL (*.stl);;PLY (*.ply);;VTK XML polydata (*.vtp);;Wavefront OBJ (*.obj)</source>
        <translation>STL (*.stl);;PLY (*.ply);;VTK XML PolyData (*.vtp);;Wavefront OBJ (*.obj)</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Exported %n mesh file(s): %1</source>
        <translation>
            <numerusform>已导出 %n 个网格文件：%1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The mesh could not be written: %1</source>
        <translation>无法写入网格：%1</translation>
    </message>
    <message>
        <location filename="../ui/vessel3d/MeshSummary.cpp" line="+20"/>
        <source>%1 px³</source>
        <translation>%1 px³</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 mm³</source>
        <translation>%1 mm³</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 µm³</source>
        <translation>%1 µm³</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 µm</source>
        <translation>%1 µm</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%1: volume %2, length %3, %n triangles</source>
        <translation>
            <numerusform>%1：体积 %2，长度 %3，%n 个三角形</numerusform>
        </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>(µm/px unknown: level-0 px)</source>
        <translation>（µm/px 未知：第 0 层像素）</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselSuggestActions</name>
    <message>
        <location filename="../ui/suggest/VesselSuggestActions.cpp" line="+32"/>
        <source>Suggest &amp;Vessels</source>
        <translation>建议血管(&amp;V)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Find candidate vessel lumens on the reference slice (Ctrl+Shift+V)</source>
        <translation>在参考切片上查找候选血管管腔（Ctrl+Shift+V）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Suggestion Settings…</source>
        <translation>建议设置…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>What Suggest Vessels looks for: the smallest lumen, how many, the lowest score</source>
        <translation>“建议血管”查找的内容：最小管腔、数量、最低评分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dismiss Suggestions</source>
        <translation>忽略建议</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>No vessels suggested: %1</source>
        <translation>未建议血管：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Vessel suggestion cancelled.</source>
        <translation>血管建议已取消。</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+34"/>
        <source>Suggesting vessels…</source>
        <translation>正在建议血管…</translation>
    </message>
    <message>
        <location line="-31"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the vessel suggestion</source>
        <translation>停止血管建议</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>No vessels found on the reference slice.</source>
        <translation>参考切片上未找到血管。</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n vessel(s) suggested: ✓ makes one an ROI, ✕ dismisses it.</source>
        <translation>
            <numerusform>已建议 %n 条血管：✓ 将其设为 ROI，✕ 忽略。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The suggestion was not made an ROI (the ROIs cannot change now).</source>
        <translation>该建议未设为 ROI（现在无法更改 ROI）。</translation>
    </message>
</context>
<context>
    <name>wsi::ui::VesselView</name>
    <message>
        <location filename="../ui/vessel3d/VesselView.cpp" line="+45"/>
        <source>Registered</source>
        <translation>已配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unregistered</source>
        <translation>未配准</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Reset camera</source>
        <translation>重置相机</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole vessel again (left drag rotates, right drag or wheel zooms, middle drag pans)</source>
        <translation>重新显示整个血管（左键拖动旋转，右键拖动或滚轮缩放，中键拖动平移）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Screenshot…</source>
        <translation>截图…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Before/after</source>
        <translation>前后对比</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the unregistered stack beside the registered one</source>
        <translation>在已配准切片堆栈旁显示未配准的切片堆栈</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sections</source>
        <translation>切片</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the registered ROI image of each section as a plane</source>
        <translation>将每张切片的已配准 ROI 图像显示为平面</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Stretch or compress the stack in z</source>
        <translation>沿 z 方向拉伸或压缩切片堆栈</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Z scale</source>
        <translation>Z 缩放</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+58"/>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Save 3D view</source>
        <translation>保存三维视图</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PNG image (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Screenshot</source>
        <translation>截图</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Could not write %1.</source>
        <translation>无法写入 %1。</translation>
    </message>
</context>
</TS>
