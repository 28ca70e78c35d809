// SPDX-License-Identifier: BSD-3-Clause
#include "pqAccentPencilDisplayBehavior.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "vtkPVDataInformation.h"
#include "vtkPVRenderView.h"
#include "vtkPVXMLElement.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"

#include <QPointer>
#include <QTimer>

#include <cstring>

pqAccentPencilDisplayBehavior::pqAccentPencilDisplayBehavior(QObject* parent)
  : Superclass(parent)
{
}

pqAccentPencilDisplayBehavior::~pqAccentPencilDisplayBehavior() = default;

void pqAccentPencilDisplayBehavior::startup()
{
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
        viewProxy->UpdateVTKObjects();
        renderView->resetDisplay();
      }
      view->render();
    });
}
