// SPDX-License-Identifier: BSD-3-Clause
#include "pqAccentPencilBehavior.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqDataRepresentation.h"
#include "pqPVApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqProgressManager.h"
#include "pqPythonManager.h"
#include "pqRenderView.h"
#include "pqServerManagerModel.h"
#include "vtkAlgorithm.h"
#include "vtkPVDataInformation.h"
#include "vtkPVRenderView.h"
#include "vtkPVXMLElement.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"

#include <QAbstractButton>
#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QMainWindow>
#include <QPointer>
#include <QStatusBar>
#include <QTimer>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>

pqAccentPencilBehavior::pqAccentPencilBehavior(QObject* parent)
  : Superclass(parent)
{
}

pqAccentPencilBehavior::~pqAccentPencilBehavior() = default;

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

void pqAccentPencilBehavior::startup()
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
  // Abort is offered for runs the user starts with Apply, not for scripts (the Python
  // shell, macros, --script), where processing events mid-run would re-enter them.
  QTimer::singleShot(0, this,
    [this]()
    {
      QWidget* window = pqCoreUtilities::mainWidget();
      auto* apply = window ? window->findChild<QAbstractButton*>("Accept") : nullptr;
      if (apply)
      {
        QObject::connect(
          apply, &QAbstractButton::pressed, this, [this]() { this->InApply = true; });
      }
    });
  QObject::connect(pqApplicationCore::instance()->getServerManagerModel(),
    &pqServerManagerModel::representationAdded, this,
    &pqAccentPencilBehavior::onRepresentationAdded);
  pqProgressManager* progress = pqApplicationCore::instance()->getProgressManager();
  QObject::connect(
    progress, &pqProgressManager::progress, this, &pqAccentPencilBehavior::onProgress);
  QObject::connect(
    progress, &pqProgressManager::progressEndEvent, this, &pqAccentPencilBehavior::onProgressEnd);
  QObject::connect(progress, &pqProgressManager::abort, this, &pqAccentPencilBehavior::onAbort);
}

namespace
{
// The plugin's filters in this (builtin) session, with their algorithms.
QList<QPair<pqPipelineSource*, vtkAlgorithm*>> PluginFilters()
{
  QList<QPair<pqPipelineSource*, vtkAlgorithm*>> filters;
  for (pqPipelineSource* source :
    pqApplicationCore::instance()->getServerManagerModel()->findItems<pqPipelineSource*>())
  {
    vtkSMProxy* proxy = source->getProxy();
    const char* name = proxy ? proxy->GetXMLName() : nullptr;
    if (name && std::strncmp(name, "AccentPencil", 12) == 0)
    {
      if (auto* algorithm = vtkAlgorithm::SafeDownCast(proxy->GetClientSideObject()))
      {
        filters.push_back(qMakePair(source, algorithm));
      }
    }
  }
  return filters;
}

// ParaView's progress text is the algorithm's progress text or its class name without
// "vtk": is it one of ours?
bool IsPluginProgress(const QString& message)
{
  if (message.startsWith("Pencil drawing"))
  {
    return true;
  }
  for (const auto& filter : PluginFilters())
  {
    vtkAlgorithm* algorithm = filter.second;
    const QString name = QString(algorithm->GetClassName()).mid(3);
    if (message.startsWith(name) ||
      (algorithm->GetProgressText() && message.startsWith(algorithm->GetProgressText())))
    {
      return true;
    }
  }
  return false;
}
}

void pqAccentPencilBehavior::onProgress(const QString& message, int)
{
  if (!this->InApply || this->InEvents || !IsPluginProgress(message))
  {
    return;
  }
  pqProgressManager* manager = pqApplicationCore::instance()->getProgressManager();
  if (!this->AbortEnabled)
  {
    manager->setEnableAbort(true);
    this->AbortEnabled = true;
    // Only the status bar (progress and Abort) stays usable while the filter runs.
    if (auto* window = qobject_cast<QMainWindow*>(pqCoreUtilities::mainWidget()))
    {
      for (QWidget* child : window->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
      {
        if (child->isEnabled() && child != window->statusBar())
        {
          child->setEnabled(false);
          this->Disabled.push_back(child);
        }
      }
    }
    this->SinceEvents.start();
  }
  if (this->SinceEvents.elapsed() >= 100)
  {
    // ParaView's own filter drops every press not addressed to the button itself, but a
    // click reaches the window first: let presses through, the disabled widgets and
    // eventFilter() keep them from anything but the Abort button.
    this->InEvents = true;
    const bool unblocked = manager->unblockEvents(true);
    QCoreApplication::instance()->installEventFilter(this);
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QCoreApplication::instance()->removeEventFilter(this);
    manager->unblockEvents(unblocked);
    this->InEvents = false;
    this->SinceEvents.restart();
  }
}

bool pqAccentPencilBehavior::eventFilter(QObject* watched, QEvent* event)
{
  switch (event->type())
  {
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::Shortcut:
    case QEvent::ShortcutOverride:
      return true;
    default:
      return this->Superclass::eventFilter(watched, event);
  }
}

void pqAccentPencilBehavior::onProgressEnd()
{
  this->InApply = false;
  if (this->AbortEnabled)
  {
    pqApplicationCore::instance()->getProgressManager()->setEnableAbort(false);
    this->AbortEnabled = false;
    for (const QPointer<QWidget>& widget : this->Disabled)
    {
      if (widget)
      {
        widget->setEnabled(true);
      }
    }
    this->Disabled.clear();
  }
  // The aborted output counts as up to date. Light Apply up; when it is clicked (the
  // panel marks the proxy unmodified just before it updates), the filter runs again.
  // Deferred until the Apply that ran it has finished (it marks its proxies unmodified
  // last), and no Modified() now: ParaView would redraw at once.
  const QList<QPointer<QObject>> aborted = this->Aborted;
  QTimer::singleShot(0, this,
    [this, aborted]()
    {
      for (const QPointer<QObject>& object : aborted)
      {
        if (auto* source = qobject_cast<pqPipelineSource*>(object.data()))
        {
          this->RunAgainOnApply(source);
        }
      }
    });
  this->Aborted.clear();
}

void pqAccentPencilBehavior::RunAgainOnApply(pqPipelineSource* source)
{
  source->setModifiedState(pqProxy::MODIFIED);
  QPointer<pqPipelineSource> watched = source;
  auto connection = std::make_shared<QMetaObject::Connection>();
  *connection = QObject::connect(source, &pqProxy::modifiedStateChanged, this,
    [watched, connection](pqServerManagerModelItem*)
    {
      if (watched && watched->modifiedState() == pqProxy::UNMODIFIED)
      {
        if (auto* algorithm =
              vtkAlgorithm::SafeDownCast(watched->getProxy()->GetClientSideObject()))
        {
          algorithm->Modified();
        }
        // And the views showing it update on this Apply (no property changed).
        watched->getProxy()->MarkModified(watched->getProxy());
        QObject::disconnect(*connection);
      }
    });
}

void pqAccentPencilBehavior::onAbort()
{
  for (const auto& filter : PluginFilters())
  {
    // Running: part way through (an idle filter's progress is 0 or 1).
    const double progress = filter.second->GetProgress();
    if (progress > 0.0 && progress < 1.0)
    {
      filter.second->SetAbortExecute(1);
      this->Aborted.push_back(filter.first);
    }
  }
}

void pqAccentPencilBehavior::shutdown() {}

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

void pqAccentPencilBehavior::onRepresentationAdded(pqRepresentation* added)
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
