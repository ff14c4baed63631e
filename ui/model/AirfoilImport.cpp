#include "model/AirfoilImport.h"

#include "io/AirfoilFile.h"

namespace harley::ui {

AirfoilImport importAirfoils(const QStringList& files, const pipeline::FarField& farField) {
  std::vector<AirfoilElement> elements;
  AirfoilImport out;
  for (const QString& file : files) {
    elements.push_back(readAirfoilFile(file.toStdString()));
    const AirfoilElement& e = elements.back();
    out.report << QStringLiteral("Airfoil element %1 %2: %3, %4 points%5")
                      .arg(elements.size())
                      .arg(file, QString::fromLatin1(airfoilLayoutName(e.layout)))
                      .arg(e.curve.points.size())
                      .arg(e.openTrailingEdge ? QStringLiteral(", blunt trailing edge closed") : QString());
  }
  pipeline::AirfoilDomainInput made = pipeline::airfoilInput(elements, farField);
  out.input = std::move(made.input);
  out.markers = std::move(made.markers);
  return out;
}

}  // namespace harley::ui
