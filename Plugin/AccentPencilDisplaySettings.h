// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AccentPencilDisplaySettings.h
 * @brief How ParaView colours the plugin's grey outputs by default (plugin initializer).
 *
 * Arrays named Pencil, Strokes, Edges, MultiResolution and LIC get the "Pencil" preset
 * (Presets/AccentPencilPresets.json: black graphite to white paper, R = G = B), and
 * Pencil, Strokes and Edges keep the range [0, 1] (white paper stays white however little
 * ink a drawing has); PencilRGB, which pvpython colours by magnitude, gets the same ramp
 * over its magnitude's range. The settings are added in memory at the lowest priority: a user's
 * own default colour map for these arrays wins, and nothing is written to their settings.
 */
#ifndef AccentPencilDisplaySettings_h
#define AccentPencilDisplaySettings_h

/// Called by ParaView when the plugin loads, in the GUI, pvpython and pvbatch.
void AccentPencilRegisterDisplaySettings();

#endif
