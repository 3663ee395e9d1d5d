// Resizes a top-level X11 window found by its title, for the viewer's resize test:
//   x11_resize TITLE WIDTH HEIGHT
// Waits up to 10 s for the window to appear. Under Xvfb there is no window manager, so the request
// takes effect at once and the client gets a ConfigureNotify, as after a user's drag.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include <X11/Xlib.h>

namespace {

Window find(Display* d, Window w, const char* title) {
    char* name = nullptr;
    if (XFetchName(d, w, &name) && name) {
        const bool match = std::strcmp(name, title) == 0;
        XFree(name);
        if (match) return w;
    }
    Window root, parent, *children = nullptr;
    unsigned n = 0;
    if (!XQueryTree(d, w, &root, &parent, &children, &n)) return 0;
    Window found = 0;
    for (unsigned i = 0; i < n && !found; ++i) found = find(d, children[i], title);
    if (children) XFree(children);
    return found;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: x11_resize TITLE WIDTH HEIGHT\n");
        return 2;
    }
    Display* d = XOpenDisplay(nullptr);
    if (!d) {
        std::printf("x11_resize: cannot open the display\n");
        return 1;
    }
    Window w = 0;
    for (int i = 0; i < 200 && !w; ++i) {
        w = find(d, DefaultRootWindow(d), argv[1]);
        if (!w) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!w) {
        std::printf("x11_resize: no window titled \"%s\"\n", argv[1]);
        return 1;
    }
    XResizeWindow(d, w, unsigned(std::atoi(argv[2])), unsigned(std::atoi(argv[3])));
    XSync(d, False);
    XCloseDisplay(d);
    return 0;
}
