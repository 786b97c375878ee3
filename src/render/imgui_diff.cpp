// ImGuiDrawDiff: copies of the draw lists, compared vertex by vertex.
#include "imgui_diff.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace slerpviz {

// A copy of what one draw list drew (its geometry and commands), to compare the next with.
struct DrawnList {
    std::vector<ImDrawVert> vertices;
    std::vector<ImDrawIdx> indices;
    std::vector<ImDrawCmd> commands;
};

struct ImGuiDrawDiff::Lists {
    std::vector<DrawnList> lists;
    ImVec2 displaySize;
};

namespace {

bool sameVertex(const ImDrawVert& a, const ImDrawVert& b) {
    return a.pos.x == b.pos.x && a.pos.y == b.pos.y && a.uv.x == b.uv.x && a.uv.y == b.uv.y && a.col == b.col;
}

bool sameCommand(const ImDrawCmd& a, const ImDrawCmd& b) {
    return a.ClipRect.x == b.ClipRect.x && a.ClipRect.y == b.ClipRect.y && a.ClipRect.z == b.ClipRect.z &&
           a.ClipRect.w == b.ClipRect.w && a.TextureId == b.TextureId && a.VtxOffset == b.VtxOffset &&
           a.IdxOffset == b.IdxOffset && a.ElemCount == b.ElemCount && a.UserCallback == b.UserCallback;
}

// The pixels a triangle of a list can touch: its box, a pixel out for rounding.
void addTriangle(std::vector<PixelRect>& out, const ImDrawVert* v, const ImDrawIdx* tri) {
    float x0 = v[tri[0]].pos.x, y0 = v[tri[0]].pos.y, x1 = x0, y1 = y0;
    for (int k = 1; k < 3; ++k) {
        const ImVec2 p = v[tri[k]].pos;
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    out.push_back({int(std::floor(x0)) - 1, int(std::floor(y0)) - 1, int(std::ceil(x1)) + 1, int(std::ceil(y1)) + 1});
}

// Every triangle of a list (with its command's vertex offset).
template <class Fn> void forEachTriangle(const std::vector<ImDrawCmd>& cmds, Fn fn) {
    for (const ImDrawCmd& c : cmds)
        for (unsigned e = 0; e + 2 < c.ElemCount; e += 3) fn(c.VtxOffset, c.IdxOffset + e);
}

} // namespace

ImGuiDrawDiff::ImGuiDrawDiff() = default;
ImGuiDrawDiff::~ImGuiDrawDiff() = default;

void ImGuiDrawDiff::forget() { drawn_.reset(); }

void ImGuiDrawDiff::remember(const ImDrawData* d) {
    if (!d) {
        forget();
        return;
    }
    auto lists = std::make_unique<Lists>();
    lists->displaySize = d->DisplaySize;
    lists->lists.resize(size_t(d->CmdListsCount));
    for (int n = 0; n < d->CmdListsCount; ++n) {
        const ImDrawList& l = *d->CmdLists[n];
        lists->lists[size_t(n)] = {{l.VtxBuffer.begin(), l.VtxBuffer.end()}, {l.IdxBuffer.begin(), l.IdxBuffer.end()},
                                   {l.CmdBuffer.begin(), l.CmdBuffer.end()}};
    }
    drawn_ = std::move(lists);
}

std::optional<std::vector<PixelRect>> ImGuiDrawDiff::changedSince(const ImDrawData* d) const {
    if (!drawn_ || !d || d->DisplayPos.x != 0.0f || d->DisplayPos.y != 0.0f || d->FramebufferScale.x != 1.0f ||
        d->FramebufferScale.y != 1.0f || d->DisplaySize.x != drawn_->displaySize.x || d->DisplaySize.y != drawn_->displaySize.y ||
        size_t(d->CmdListsCount) != drawn_->lists.size())
        return std::nullopt;
    // Lists (windows) compared in order. The same commands and counts: the triangles with a
    // vertex that moved or changed, before and after; else all of both lists' triangles.
    std::vector<PixelRect> rects;
    for (int n = 0; n < d->CmdListsCount; ++n) {
        const ImDrawList& now = *d->CmdLists[n];
        const DrawnList& was = drawn_->lists[size_t(n)];
        const std::vector<ImDrawCmd> cmds(now.CmdBuffer.begin(), now.CmdBuffer.end());
        bool same = size_t(now.VtxBuffer.Size) == was.vertices.size() && size_t(now.IdxBuffer.Size) == was.indices.size() &&
                    cmds.size() == was.commands.size();
        for (size_t c = 0; same && c < cmds.size(); ++c) same = sameCommand(cmds[c], was.commands[c]) && !cmds[c].UserCallback;
        for (int i = 0; same && i < now.IdxBuffer.Size; ++i) same = now.IdxBuffer[i] == was.indices[size_t(i)];
        if (!same) {
            forEachTriangle(was.commands, [&](unsigned vo, unsigned io) { addTriangle(rects, was.vertices.data() + vo, was.indices.data() + io); });
            forEachTriangle(cmds, [&](unsigned vo, unsigned io) { addTriangle(rects, now.VtxBuffer.Data + vo, now.IdxBuffer.Data + io); });
            continue;
        }
        std::vector<char> moved(was.vertices.size());
        bool any = false;
        for (size_t v = 0; v < moved.size(); ++v) any |= (moved[v] = !sameVertex(now.VtxBuffer[int(v)], was.vertices[v])) != 0;
        if (!any) continue;
        forEachTriangle(cmds, [&](unsigned vo, unsigned io) {
            const ImDrawIdx* t = now.IdxBuffer.Data + io;
            if (!moved[vo + t[0]] && !moved[vo + t[1]] && !moved[vo + t[2]]) return;
            addTriangle(rects, was.vertices.data() + vo, was.indices.data() + io);
            addTriangle(rects, now.VtxBuffer.Data + vo, t);
        });
    }
    if (rects.empty()) return rects;
    return mergedDamage(rects, int(d->DisplaySize.x), int(d->DisplaySize.y));
}

void renderImGuiWithin(ImDrawData* d, const PixelRect& within, const std::function<void(ImDrawData*)>& render) {
    std::vector<ImVec4> clips;
    for (int n = 0; n < d->CmdListsCount; ++n)
        for (ImDrawCmd& c : d->CmdLists[n]->CmdBuffer) {
            clips.push_back(c.ClipRect);
            c.ClipRect = ImVec4(std::max(c.ClipRect.x, float(within.x0)), std::max(c.ClipRect.y, float(within.y0)),
                                std::min(c.ClipRect.z, float(within.x1)), std::min(c.ClipRect.w, float(within.y1)));
        }
    render(d);
    size_t k = 0;
    for (int n = 0; n < d->CmdListsCount; ++n)
        for (ImDrawCmd& c : d->CmdLists[n]->CmdBuffer) c.ClipRect = clips[k++];
}

} // namespace slerpviz
