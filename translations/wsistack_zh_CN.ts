<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN" sourcelanguage="en">
<context>
    <name>wsi::ui</name>
    <message>
        <location filename="../ui/main/LaunchOptions.cpp" line="+13"/>
        <source>--roi needs x,y,w,h[,name], got &quot;%1&quot;</source>
        <translation>--roi 需要 x,y,w,h[,名称]，实际为“%1”</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>--roi: &quot;%1&quot; is not a valid %2</source>
        <translation>--roi：“%1”不是有效的%2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>coordinate</source>
        <translation>坐标</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>size</source>
        <translation>尺寸</translation>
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
    <message>
        <location line="+8"/>
        <source>ROI %1</source>
        <translation>ROI %1</translation>
    </message>
</context>
<context>
    <name>wsi::ui::Language</name>
    <message>
        <location filename="../ui/main/Language.cpp" line="+66"/>
        <source>&amp;Settings</source>
        <translation>设置(&amp;S)</translation>
    </message>
    <message>
        <location line="+27"/>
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
    <name>wsi::ui::MainActions</name>
    <message>
        <location filename="../ui/main/MainActions.cpp" line="+24"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open &amp;Folder…</source>
        <translation>打开文件夹(&amp;F)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open F&amp;iles…</source>
        <translation>打开文件(&amp;I)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Recent Stacks</source>
        <translation>最近的切片堆栈(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location line="+5"/>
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
        <location line="+5"/>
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
        <location line="+6"/>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 files in %2</source>
        <translation>%2 中的 %1 个文件</translation>
    </message>
</context>
<context>
    <name>wsi::ui::MainWindow</name>
    <message>
        <location filename="../ui/main/MainWindow.cpp" line="+37"/>
        <location line="+114"/>
        <source>WSIStack</source>
        <translation>WSIStack</translation>
    </message>
    <message>
        <location line="-99"/>
        <source>Cannot read tiles: %1</source>
        <translation>无法读取图块：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x %1, y %2 px</source>
        <translation>x %1, y %2 像素</translation>
    </message>
    <message>
        <location line="+13"/>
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
        <location line="+51"/>
        <source>Cannot open the stack</source>
        <translation>无法打开切片堆栈</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>WSIStack — %1</source>
        <translation>WSIStack — %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1
Usage: wsistack [DIR | FILES…] [--roi x,y,w,h[,name]]…</source>
        <translation>%1
用法：wsistack [目录 | 文件…] [--roi x,y,w,h[,名称]]…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Cannot open this slice:
%1</source>
        <translation>无法打开此切片：
%1</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Zoom %1 %</source>
        <translation>缩放 %1 %</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 µm/px</source>
        <translation>%1 µm/像素</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>µm/px unknown</source>
        <translation>µm/像素 未知</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Slice %1 / %2</source>
        <translation>切片 %1 / %2</translation>
    </message>
    <message>
        <location line="+5"/>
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
    <name>wsi::ui::ParamLabels</name>
    <message>
        <location filename="../ui/register/ParamLabels.cpp" line="+11"/>
        <source>Analysis max side</source>
        <translation>分析图像最大边长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coarse angle step deg</source>
        <translation>粗略角度步长（°）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coarse max side</source>
        <translation>粗略搜索最大边长</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+1"/>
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
        <location line="+1"/>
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
        <location line="+1"/>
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
        <location line="+1"/>
        <source>Max jump fraction</source>
        <translation>最大跳变比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max keypoints</source>
        <translation>最大关键点数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max pair shift fraction</source>
        <translation>每对最大位移比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max matches</source>
        <translation>最大匹配数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max roi side</source>
        <translation>ROI 最大边长</translation>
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
        <source>Min area fraction</source>
        <translation>最小面积比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Min matches</source>
        <translation>最少匹配数</translation>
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
        <source>Spatial weight</source>
        <translation>空间权重</translation>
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
        <location filename="../ui/register/ParamsDialog.cpp" line="+68"/>
        <source>Registration parameters</source>
        <translation>配准参数</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Defaults</source>
        <translation>默认值</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Please correct these parameters:</source>
        <translation>请更正以下参数：</translation>
    </message>
</context>
<context>
    <name>wsi::ui::RegisterPanel</name>
    <message>
        <location filename="../ui/register/RegisterPanel.cpp" line="+16"/>
        <source>Register</source>
        <translation>配准</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+11"/>
        <source>Open a stack first.</source>
        <translation>请先打开一个切片堆栈。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Draw an ROI on the reference slice first.</source>
        <translation>请先在参考切片上绘制一个 ROI。</translation>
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
        <location line="+15"/>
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
        <location line="+17"/>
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
        <location filename="../ui/main/RegistrationDocks.cpp" line="+18"/>
        <source>Register</source>
        <translation>配准</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <location line="+43"/>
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
    <name>wsi::ui::RegistrationWorker</name>
    <message>
        <location filename="../ui/register/RegistrationWorker.cpp" line="+53"/>
        <source>unknown error</source>
        <translation>未知错误</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ResultsPanel</name>
    <message>
        <location filename="../ui/results/ResultsPanel.cpp" line="+23"/>
        <source>ok</source>
        <translation>正常</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+82"/>
        <source>fallback</source>
        <translation>回退</translation>
    </message>
    <message>
        <location line="-81"/>
        <location line="+79"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="-78"/>
        <source>skipped</source>
        <translation>已跳过</translation>
    </message>
    <message>
        <location line="+25"/>
        <location line="+89"/>
        <source>Dice per consecutive pair</source>
        <translation>每对相邻切片的 Dice</translation>
    </message>
    <message>
        <location line="-83"/>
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
        <source>Matches per level</source>
        <translation>每层匹配数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Fine</source>
        <translation>精细</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Flags</source>
        <translation>标记</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>No registration yet.</source>
        <translation>尚未配准。</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>few matches</source>
        <translation>匹配过少</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>consecutive pair (slices)</source>
        <translation>相邻切片对（切片）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Dice</source>
        <translation>Dice</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Dice per consecutive pair (no lumen masks known)</source>
        <translation>每对相邻切片的 Dice（无已知管腔掩膜）</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1 slices registered onto slice %2 in %3 s</source>
        <translation>%1 张切片已在 %3 秒内配准到切片 %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: Dice %2 ± %3 (%4 pairs)</source>
        <translation>%1：Dice %2 ± %3（%4 对）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Dice: no lumen masks known for this stack.</source>
        <translation>Dice：此切片堆栈没有已知的管腔掩膜。</translation>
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
        <location filename="../ui/roi/RoiModel.cpp" line="+14"/>
        <source>Add %1</source>
        <translation>添加 %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Delete %1</source>
        <translation>删除 %1</translation>
    </message>
    <message>
        <location line="+66"/>
        <location line="+1"/>
        <source>ROI %1</source>
        <translation>ROI %1</translation>
    </message>
    <message>
        <location line="+15"/>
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
        <location line="+5"/>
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
    <name>wsi::ui::SliceOpener</name>
    <message>
        <location filename="../ui/main/SliceOpener.cpp" line="+23"/>
        <source>unknown error opening %1</source>
        <translation>打开 %1 时发生未知错误</translation>
    </message>
</context>
<context>
    <name>wsi::ui::SlideView</name>
    <message>
        <location filename="../ui/view/SlideView.cpp" line="+275"/>
        <source>Open a folder of slides (Ctrl+O) or drop slides here</source>
        <translation>打开切片文件夹 (Ctrl+O) 或将切片拖放到此处</translation>
    </message>
</context>
<context>
    <name>wsi::ui::ThumbnailStrip</name>
    <message>
        <location filename="../ui/main/ThumbnailStrip.cpp" line="+174"/>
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
</TS>
