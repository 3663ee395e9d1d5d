// Drives a top-level X11 window, found by its title, for the viewer's resize and input tests:
//   x11_input TITLE STEP...
// Steps: resize W H | key KEYSYM (XK name: s, F12, Escape) | drag BUTTON X0 Y0 X1 Y1 | scroll N X Y |
//        wait MS
// Waits up to 10 s for the window. Under Xvfb there is no window manager: a resize takes effect at once,
// and the window is given the input focus. The pointer is really moved (XWarpPointer), because GLFW and
// ImGui read its position from the server; buttons and keys are sent to the window as events.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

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

void pause(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

void button(Display* d, Window w, bool press, unsigned b, int x, int y) {
    XEvent e{};
    e.xbutton.type = press ? ButtonPress : ButtonRelease;
    e.xbutton.display = d;
    e.xbutton.window = w;
    e.xbutton.root = DefaultRootWindow(d);
    e.xbutton.time = CurrentTime;
    e.xbutton.x = x;
    e.xbutton.y = y;
    e.xbutton.same_screen = True;
    e.xbutton.button = b;
    e.xbutton.state = press ? 0 : (Button1Mask << (b - 1));
    XSendEvent(d, w, True, press ? ButtonPressMask : ButtonReleaseMask, &e);
    XSync(d, False);
}

void key(Display* d, Window w, const char* name) {
    XEvent e{};
    e.xkey.display = d;
    e.xkey.window = w;
    e.xkey.root = DefaultRootWindow(d);
    e.xkey.time = CurrentTime;
    e.xkey.same_screen = True;
    e.xkey.keycode = XKeysymToKeycode(d, XStringToKeysym(name));
    e.xkey.type = KeyPress;
    XSendEvent(d, w, True, KeyPressMask, &e);
    XSync(d, False);
    pause(5);  // a tap shorter than a frame: the viewer must act on it all the same (view/keys.h)
    e.xkey.type = KeyRelease;
    XSendEvent(d, w, True, KeyReleaseMask, &e);
    XSync(d, False);
}

void move(Display* d, Window w, int x, int y) {
    XWarpPointer(d, None, w, 0, 0, 0, 0, x, y);
    XSync(d, False);
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: x11_input TITLE STEP...\n");
        return 2;
    }
    // The window may go away under a step (Esc closes it before the key's release is sent).
    XSetErrorHandler([](Display*, XErrorEvent*) { return 0; });
    Display* d = XOpenDisplay(nullptr);
    if (!d) {
        std::printf("x11_input: cannot open the display\n");
        return 1;
    }
    Window w = 0;
    for (int i = 0; i < 200 && !w; ++i) {
        w = find(d, DefaultRootWindow(d), argv[1]);
        if (!w) pause(50);
    }
    if (!w) {
        std::printf("x11_input: no window titled \"%s\"\n", argv[1]);
        return 1;
    }
    pause(300);  // the first frames: the window is mapped and ImGui has started
    XSetInputFocus(d, w, RevertToParent, CurrentTime);
    XSync(d, False);
    for (int i = 2; i < argc; ++i) {
        const std::string step = argv[i];
        auto arg = [&](int k) { return i + k < argc ? std::atoi(argv[i + k]) : 0; };
        if (step == "resize") {
            XResizeWindow(d, w, unsigned(arg(1)), unsigned(arg(2)));
            XSync(d, False);
            i += 2;
        } else if (step == "key") {
            if (i + 1 < argc) key(d, w, argv[i + 1]);
            i += 1;
        } else if (step == "drag") {
            const unsigned b = unsigned(arg(1));
            const int x0 = arg(2), y0 = arg(3), x1 = arg(4), y1 = arg(5);
            move(d, w, x0, y0);
            pause(100);
            button(d, w, true, b, x0, y0);
            pause(200);  // the press is seen at the start point before the pointer moves
            for (int s = 1; s <= 10; ++s) {
                move(d, w, x0 + (x1 - x0) * s / 10, y0 + (y1 - y0) * s / 10);
                pause(40);
            }
            button(d, w, false, b, x1, y1);
            pause(100);
            i += 5;
        } else if (step == "scroll") {
            const int n = arg(1);
            move(d, w, arg(2), arg(3));
            pause(50);
            for (int k = 0; k < std::abs(n); ++k) {
                button(d, w, true, n > 0 ? 4 : 5, arg(2), arg(3));
                button(d, w, false, n > 0 ? 4 : 5, arg(2), arg(3));
                pause(50);
            }
            i += 3;
        } else if (step == "wait") {
            pause(arg(1));
            i += 1;
        } else {
            std::printf("x11_input: unknown step %s\n", step.c_str());
            return 2;
        }
    }
    XCloseDisplay(d);
    return 0;
}
