#pragma once
/// \file AppResources.h
/// The resources compiled into the studio (resources/studio_resources.qrc): the application icon and the
/// third-party licences. The mesh view's colour map is code (MeshView's lookup table), not a resource.

#include <QIcon>
#include <QString>

namespace harley::ui {

/// Registers the resources of the harley_ui library (a static library, so they are registered
/// explicitly); every function below calls it, and calling it again does nothing.
void initResources();
/// The application icon, every PNG size of resources/icons (16 to 256 pixels).
QIcon applicationIcon();
/// resources/licences/THIRD-PARTY.md: the libraries and data the product uses and their licences.
QString thirdPartyLicences();
/// The product's version (CMake's project version, through the generated Version.h).
QString versionString();

}  // namespace harley::ui
