// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqAccentPencilDisplayBehavior
 * @brief   In the ParaView GUI, shows a drawing as a drawing when it is first displayed.
 *
 * ParaView shows a new image coloured through Cool to Warm with a colour legend, in a
 * 3D perspective camera. For the proxies whose XML carries the hint
 * `<AccentPencilDisplay colors="grey|direct"/>` (the drawing and its grey stages, LIC,
 * the photograph reader) this behaviour, once per new representation and after ParaView's
 * own Apply handling, hides the legend, shows photographs in their own colours
 * (colors="direct": Map Scalars off) and, when the image is alone in a render view,
 * switches the view to 2D interaction (parallel projection) and fits the camera to it.
 * The grey colour map itself comes from AccentPencilDisplaySettings, so it also holds
 * in pvpython and pvbatch. At startup it also puts the plugin's macros ("Photo to
 * Pencil Drawing", "Flow LIC of the Vortex Street") in the Macros menu.
 */
#ifndef pqAccentPencilDisplayBehavior_h
#define pqAccentPencilDisplayBehavior_h

#include <QObject>

class pqRepresentation;

class pqAccentPencilDisplayBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqAccentPencilDisplayBehavior(QObject* parent = nullptr);
  ~pqAccentPencilDisplayBehavior() override;

  void startup();
  void shutdown();

private Q_SLOTS:
  void onRepresentationAdded(pqRepresentation* representation);

private:
  Q_DISABLE_COPY(pqAccentPencilDisplayBehavior)
};

#endif
