// Build-time tool: renders the application's SVG icon into square PNGs for the hicolor theme.
//   wsistack_render_icon ICON.svg OUTDIR SIZE...   ->   OUTDIR/<SIZE>x<SIZE>.png
// Uses Qt's own SVG renderer (QImage raster painting, no display), so building the package needs
// neither rsvg-convert nor inkscape.
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s ICON.svg OUTDIR SIZE...\n", argv[0]);
    return 2;
  }
  // No QGuiApplication: raster painting of an SVG without text needs no platform plug-in.
  QSvgRenderer renderer(QString::fromLocal8Bit(argv[1]));
  if (!renderer.isValid()) {
    std::fprintf(stderr, "%s: cannot read the SVG icon %s\n", argv[0], argv[1]);
    return 1;
  }
  const QString outDir = QString::fromLocal8Bit(argv[2]);
  for (int i = 3; i < argc; ++i) {
    const int size = std::stoi(argv[i]);
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    renderer.render(&painter, QRectF(0, 0, size, size));
    painter.end();
    const QString path = QStringLiteral("%1/%2x%2.png").arg(outDir).arg(size);
    if (!image.save(path, "PNG")) {
      std::fprintf(stderr, "%s: cannot write %s\n", argv[0], qPrintable(path));
      return 1;
    }
  }
  return 0;
}
