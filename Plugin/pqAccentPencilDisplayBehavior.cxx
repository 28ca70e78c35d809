// SPDX-License-Identifier: BSD-3-Clause
#include "pqAccentPencilDisplayBehavior.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqPVApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqPythonManager.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "vtkPVDataInformation.h"
#include "vtkPVRenderView.h"
#include "vtkPVXMLElement.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"

#include <QDir>
#include <QFileInfo>
#include <QPointer>
#include <QTimer>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

pqAccentPencilDisplayBehavior::pqAccentPencilDisplayBehavior(QObject* parent)
  : Superclass(parent)
{
}

pqAccentPencilDisplayBehavior::~pqAccentPencilDisplayBehavior() = default;

namespace
{
// The plugin's macros (Macros menu) live in <prefix>/share/accentpencil/Macros, the
// plugin in <prefix>/lib[/<multiarch>]/paraview-5.11/plugins/AccentPencil: found from the
// plugin's own path, so the build tree and any install prefix work alike.
QString FindMacroDirectory()
{
  Dl_info info;
  if (!dladdr(reinterpret_cast<void*>(&FindMacroDirectory), &info) || !info.dli_fname)
  {
    return QString();
  }
  QDir dir = QFileInfo(QString::fromLocal8Bit(info.dli_fname)).absoluteDir();
  for (int up = 0; up < 6 && dir.cdUp(); ++up)
  {
    const QString candidate = dir.filePath("share/accentpencil/Macros");
    if (QFileInfo(candidate).isDir())
    {
      return candidate;
    }
  }
  return QString();
}
}

void pqAccentPencilDisplayBehavior::startup()
{
  // ParaView reads PV_MACRO_PATH each time it rebuilds the Macros menu; adding the
  // folder there (in this process only) keeps the macros through every rebuild.
  // Deferred: a plugin found on PV_PLUGIN_PATH starts before the Macros menu is built.
  QTimer::singleShot(0, this,
    []()
    {
      const QString macros = FindMacroDirectory();
      pqPythonManager* python = pqPVApplicationCore::instance()
        ? pqPVApplicationCore::instance()->pythonManager()
        : nullptr;
      if (macros.isEmpty() || !python)
      {
        return;
      }
      const char* current = std::getenv("PV_MACRO_PATH");
      const QString path =
        current && *current ? QString::fromLocal8Bit(current) + ":" + macros : macros;
      setenv("PV_MACRO_PATH", path.toLocal8Bit().constData(), 1);
      python->updateMacroList();
    });
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(),
    &pqServerManagerModel::representationAdded, this,
    &pqAccentPencilDisplayBehavior::onRepresentationAdded);
}

void pqAccentPencilDisplayBehavior::shutdown() {}

namespace
{
const char* DisplayHint(pqDataRepresentation* representation)
{
  pqPipelineSource* source = representation->getInput();
  vtkSMSourceProxy* proxy = source ? source->getSourceProxy() : nullptr;
  vtkPVXMLElement* hints = proxy ? proxy->GetHints() : nullptr;
  vtkPVXMLElement* display =
    hints ? hints->FindNestedElementByName("AccentPencilDisplay") : nullptr;
  return display ? display->GetAttribute("colors") : nullptr;
}

bool IsFlatImage(pqDataRepresentation* representation)
{
  vtkPVDataInformation* info = representation->getInputDataInformation();
  if (!info || info->GetDataSetType() != VTK_IMAGE_DATA)
  {
    return false;
  }
  const int* extent = info->GetExtent();
  return extent[4] == extent[5];
}
}

namespace
{
// ResetCamera frames the bounding sphere, which leaves a wide margin around a flat
// image; a drawing is looked at whole, edge to edge (2% margin).
void FitParallelScale(vtkSMProxy* viewProxy, const double bounds[6])
{
  int size[2] = { 0, 0 };
  vtkSMPropertyHelper(viewProxy, "ViewSize").Get(size, 2);
  if (size[0] <= 0 || size[1] <= 0)
  {
    return;
  }
  const double halfWidth = 0.5 * (bounds[1] - bounds[0]);
  const double halfHeight = 0.5 * (bounds[3] - bounds[2]);
  const double scale = 1.02 * std::max(halfHeight, halfWidth * size[1] / size[0]);
  if (scale > 0.0)
  {
    vtkSMPropertyHelper(viewProxy, "CameraParallelScale").Set(scale);
    viewProxy->UpdateVTKObjects();
  }
}
}

void pqAccentPencilDisplayBehavior::onRepresentationAdded(pqRepresentation* added)
{
  // Deferred: on Apply, ParaView shows the colour legend after creating the
  // representation, within the same call; a zero timer runs once that is done.
  QPointer<pqDataRepresentation> representation = qobject_cast<pqDataRepresentation*>(added);
  if (!representation)
  {
    return;
  }
  QTimer::singleShot(0, this,
    [representation]()
    {
      if (!representation || !representation->getView())
      {
        return;
      }
      const char* colors = DisplayHint(representation);
      if (!colors)
      {
        return;
      }
      vtkSMProxy* proxy = representation->getProxy();
      pqView* view = representation->getView();
      if (std::strcmp(colors, "direct") == 0 && proxy->GetProperty("MapScalars"))
      {
        vtkSMPropertyHelper(proxy, "MapScalars").Set(0);
        proxy->UpdateVTKObjects();
      }
      vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view->getProxy(), false);
      auto* renderView = qobject_cast<pqRenderView*>(view);
      if (renderView && renderView->getNumberOfVisibleDataRepresentations() == 1 &&
        IsFlatImage(representation))
      {
        vtkSMProxy* viewProxy = renderView->getProxy();
        vtkSMPropertyHelper(viewProxy, "InteractionMode").Set(vtkPVRenderView::INTERACTION_MODE_2D);
        // 2D mode projects in parallel; the property says so too, so a switch to 3D
        // rotation keeps the drawing undistorted.
        vtkSMPropertyHelper(viewProxy, "CameraParallelProjection").Set(1);
        viewProxy->UpdateVTKObjects();
        renderView->resetDisplay();
        FitParallelScale(viewProxy, representation->getInputDataInformation()->GetBounds());
      }
      view->render();
    });
}
